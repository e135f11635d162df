include: [!b.ya,–l]
'--include: [c.yaml]
#---
iclude: [a.sses:
include: [b.yaml]
#---
include: [c.yaml]
#---
include: [a.yaml]
processes: []

name: force_layer
rate_hz: 200
enabled: true
gains:
  kp: 0.00005
  kr: 1.0
limits: [0.1, 0.2, 0.3]
obstacles:
  - {kind: box, height: 0.02}
  - {kind: wedge, height: 0.025}

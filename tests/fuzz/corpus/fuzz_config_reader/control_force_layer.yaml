# Foot-length controller, force layer (paper eqs. 1-3; Table I: kp 0.00005, kr 1; already SI).
kp: 0.00005              # m/s per N
kr: 1.0                  # 1/s
max_dz: 0.04              # m, clamp of |dz|

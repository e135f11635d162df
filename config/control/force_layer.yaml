# Foot-length controller, force layer (paper eqs. 1-3; Table I: kp 0.00005, kr 1; already SI).
kp: 0.00005              # m/s per N
kr: 1.0                  # 1/s
max_dz: 0.04              # m, clamp of |dz|
# F/T spikes (both feet's Fz against the robot's mass times the accelerometer) are always detected and
# reported; holding a spiked reading at the last good one is off, because the check also fires while a
# healthy robot stumbles on an obstacle (docs/decisions.md, "Sensor faults").
hold_ft_spikes: false

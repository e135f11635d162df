# Foot-length controller, bump-sensor layer (paper eqs. 4-7; Table I: kp 0.005, kr 1, on encoder counts).
# The bump encoder gives about 2800 counts per metre (28 counts/cm), so in SI
#   kp = 0.005 m/s per count * 2800 counts/m = 14 /s   (error in metres, output in metres).
kp_per_s: 14.0
kr_per_s: 1.0
max_lift_m: 0.04
max_lower_m: 0.02

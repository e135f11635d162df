# Ankle orientation controller (paper eqs. 8-12; Table I: kp 0.0158, kr 6, on encoder counts).
# Eq. (8) is (two corners) - (other two) in counts: for a sole angle alpha that is
#   2 * spacing * alpha * 2800 counts/m, spacing 0.25 m (pitch, toe-heel) or 0.15 m (roll),
# so kp_pitch = 0.0158 * 1400 = 22.12 /s and kp_roll = 0.0158 * 840 = 13.272 /s.
kp_pitch_per_s: 22.12
kp_roll_per_s: 13.272
kr_per_s: 6.0
max_angle_rad: 0.25

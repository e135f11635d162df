# Foot-length controller, bump-sensor layer (paper eqs. 4-7; Table I: kp 0.005, kr 1, on encoder counts).
# The bump encoder gives about 2800 counts per metre (28 counts/cm), so in SI
#   kp = 0.005 m/s per count * 2800 counts/m = 14 /s   (error in metres, output in metres).
kp: 14.0                   # 1/s
kr: 1.0                    # 1/s
max_lift: 0.04              # m
# Lift-only (the authors' code acts on early contact only). The paper's symmetric law is max_lower 0.02:
# on the compliant robot (compliance_scale 1, 3 seeds) it raised the mean touchdown peak to 1.27 x weight
# against 1.22 with the layer off and left the feet 5 cm short; lift-only gives 0.64-0.68 (docs/decisions.md).
max_lower: 0.0              # m
# Whole swing (beyond the paper, off): 1 = the law also acts in the rising half of the swing, so a swing
# foot that sags below its plan (the stance hip's deflection, about 15-20 mm at mid-swing) or meets a
# raised floor is lifted before it scuffs. Uneven floor (8 mm strips, seeds 1-10): 10 of 10 walks kept
# (0: 7 of 10); but obstacle courses 1-60: 3 crossed (0: 13).
# docs/decisions.md, "The hold and the heading keeper". Live: walkctl set bump_layer whole_swing 1
whole_swing: 0
# Bump estimate: a corner counts as inside the travel above this compression (3 counts: above the
# sensor's noise and one-count quantisation, so a foot in the air does not trigger the layer).
in_travel_threshold_m: 0.001
min_corners_for_plane: 3
# Eq. (4) with the sole's own tilt (IMU + encoders) taken out of each corner's distance, so a tilted swing
# foot reads its sole and not its lowest corner (BumpGeometry::level_height_m). Off: the paper's plain mean.
# On, 3 seeds: final feet 11-19 mm (off: up to 24) but touchdown ratio 0.58-0.63 (off: 0.54-0.56), and
# 0 of courses 1-10 (off: 1) (docs/decisions.md, "Bump layer: lift-only by default"). Its sole tilt is the
# rigid legs' unless joint_stiffness_nm_per_rad (12 values, as the ankle layer's) is given here too.
level_height: false
# p_m = the nearest corner in travel instead of eq. (4)'s mean: where the sole first meets what is under
# it (a sole on a board's edge reads the board, not the floor beside it). On: flat touchdowns 0.49 / 1.18
# x weight (off: 0.68 / 0.92; layer off 1.30 / 1.51), feet 15 / 23 mm; courses 1-30: 2 (off: 3)
# (docs/decisions.md, "Which layer the courses need, and the nearest corner").
nearest_corner: false

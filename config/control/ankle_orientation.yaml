# Ankle orientation controller (paper eqs. 8-12; Table I: kp 0.0158, kr 6, on encoder counts).
# Eq. (8) is (two corners) - (other two) in counts: for a sole angle alpha that is
#   2 * spacing * alpha * 2800 counts/m, spacing 0.25 m (pitch, toe-heel) or 0.15 m (roll),
# so kp_pitch = 0.0158 * 1400 = 22.12 /s and kp_roll = 0.0158 * 840 = 13.272 /s.
kp_pitch: 22.12         # 1/s
kp_roll: 13.272         # 1/s
kr: 6.0                 # 1/s
max_angle: 0.25         # rad
# Stance law (not in the paper; on since 2026-12-24: docs/decisions.md, "The stance law in single support"):
# above this load (F/T Fz) a foot in single support follows the ground under it (IMU + kinematics with the
# legs' deflection + corners) without the leak, so the body stays upright while a sole settles onto an
# obstacle. Courses 1-30, noise seeds 1-3, and 31-60: see docs/decisions.md. 0 = off, the paper's law always.
stance_above: 150.0     # N
# In double support the stance law acts only on a ground tilt beyond this (0.4: never, single support
# only): the landing is left to the hold and the bump layer (on every landing the bump experiment's ratio
# is 0.69, against 0.53).
stance_double_above: 0.4  # rad
# The legs' identified joint stiffness [N m / rad] (as config/control/zmp_admittance.yaml): the stance
# law's kinematic sole tilt adds the loaded leg's deflection, which the encoders cannot see.
joint_stiffness_nm_per_rad: [0, 1500, 8000, 8000, 6000, 0, 0, 1500, 8000, 8000, 6000, 0]
# Hold (not in the paper; on since 2026-12-22: docs/decisions.md, "The hold and the heading keeper"): above
# this load a sole that does not lie flat on the ground (a corner over 2 mm up: it straddles something)
# keeps its correction, neither integrating the corners nor leaking; a flat one follows the paper's law.
# With the stance law on, the hold acts in double support (the landing) and the stance law in single support.
# With the commander's heading keeper, courses 1-90: 16 crossed (0 = the paper's law: 4); flat unchanged.
# Since the keeper's blend fix (2026-12-24), courses 1-60, noise seeds 1-3: 31 of 180 crossed, 15 with the
# ankle layer off (docs/decisions.md, "How the default stack falls").
hold_above: 150.0       # N
# Stance law only: a ground tilt below this is level, larger ones are reduced by it. 0 since the sole tilt
# includes the legs' deflection (0.02 before, when about 1.5 deg of unseen hip roll had to be ignored).
stance_deadband: 0.0    # rad
# Balance law (not in the paper; off: docs/decisions.md has its measured effect). With stance_above > 0,
# a loaded foot stops integrating the corners and drives its F/T centre of pressure to where it rights
# the body: cop_d = balance_dcm_gain * h * (tilt + tilt rate / omega), by an ankle admittance of
# balance_gain rad/s per metre of CoP error beyond balance_deadband. Replaces the stance law when > 0.
# Try it: walkctl set ankle_orientation stance_above 150; walkctl set ankle_orientation balance_gain 3
balance_gain: 0.0       # rad/(s m)
balance_dcm_gain: 1.5
balance_deadband: 0.02  # m
# Landing settle (not in the paper; docs/decisions.md, "A landing sole that settles in roll"): from touchdown
# until the landing foot carries settle_below, while the other foot carries the body, its ankle roll yields
# to its F/T centre of pressure beyond settle_deadband, so a sole landing across an edge or on an unmeasured
# slope settles without turning the body. 0 = off. On since 2026-12-25, gated by settle_gap (ungated it
# hardens flat landings: ratio 0.82); docs/decisions.md, "The landing settle, gated and bounded: on".
settle_gain: 40.0       # rad/(s m)
settle_deadband: 0.03   # m
settle_below: 200.0     # N
settle_gap: 0.003       # m; > 0: only while a corner is farther than this from the ground (a sole held off
                        # by an edge), not for a sole landing within a degree of flat on flat ground
settle_max_rate: 1.6     # rad/s; bound of the settle's rate (an impact swings the F/T's CoP off the sole)
# Bump estimate: a corner counts as inside the travel above this compression (3 counts: above the
# sensor's noise and one-count quantisation, so a foot in the air does not trigger the layer).
in_travel_threshold_m: 0.001
min_corners_for_plane: 3
# A roll bound from one side's two corners (not in the paper; off: docs/decisions.md, "The stance law in
# single support"): with the left or right pair in travel and the other pair free, the least roll the
# ground can have, when beyond this, guides the paper's law for a sole coming down. 0 = off.
edge_bound_above_rad: 0.0

# The paper's experiment gait (section III-A): 1 km/h = 0.25 m steps of 0.9 s, left foot first.
# CoM heights are whole-body CoM heights above the ground. The authors' 0.71 -> 0.68 m are pelvis-above-
# ankle heights (their code used the planned CoM as the pelvis target; 0.71 m is the straight leg); on
# this lower-limb-only model the whole-body CoM sits about 0.12 m below the pelvis, so the same bent-knee
# stance is a CoM about 0.61 m above the ground (docs/decisions.md).
# The robot's mass, ankle height and heel are not gait settings: the planner reads them from `urdf`
# (default config/robot/surena_v.urdf).
auto_start_s: 2.5          # start walking by itself after the CoM lowering; -1: wait for `walkctl walk start`
gait:
  step_length_m: 0.25
  first_step_fraction: 1.0   # first step from standstill = this x step_length_m (0.5 fell here)
  step_width_m: 0.195
  step_time_s: 0.9
  double_support_s: 0.1
  num_steps: 10
  first_swing: left
  com_height_m: 0.62
  initial_com_height_m: 0.63
  com_lowering_s: 2.0
  swing_height_m: 0.03
  initial_transfer_s: 0.6
  final_transfer_s: 1.0
  # Heel strike (src/walk_planner/include/walk_planner/heel_strike.hpp), off: toe up this much at
  # touchdown, rolling flat about the heel in double support. 0.05 (3 deg) halves the touchdown peaks
  # with the bump layer off (0.66 vs 1.22 x weight), but the bump layer then removes nothing (0.67)
  # and the feet end 4 cm short; 0.087: 0.39 mean but 1.84 max (docs/decisions.md).
  touchdown_toe_up_rad: 0.0

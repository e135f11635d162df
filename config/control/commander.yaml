# IK / joint commander.
urdf: config/robot/surena_v.urdf
blend_time_s: 1.0             # start-up blend from the measured joints to the first IK solution
velocity_limit_scale: 1.0     # fraction of the URDF joint velocity limits
soft_reach_band_m: 0.004      # ankle targets within 2 x this of full leg reach are pulled back smoothly, so a
                              # knee never snaps straight (open loop: final feet 0.13 m off without, 2 mm
                              # with; 2, 3, 5, 6 mm gave 38, 19, 16, 35 mm: docs/decisions.md)
pelvis_pitch_rad: 0.0         # constant pelvis pitch (+ forward); -0.1 frees the hip flexion limit at a
                              # lower CoM, but that walk fell here (docs/decisions.md)
lift_yields_to_hip_limit: true  # a layers' lift that would take a hip past its flexion limit is given up
                              # (as far as needed) before the step length (docs/decisions.md, "A lift the hip cannot reach")
touchdown_hold: true          # a swing foot whose F/T carries 80 N before its planned touchdown stays where
                              # it met the ground (x, y) until its next swing (walk_control/touchdown_hold.hpp;
                              # docs/decisions.md, "Early touchdown"); the ZMP layer's key of the same name
                              # must agree
heading_keeper: true          # a stance foot that spins turns the swing foot's target back by the spin, so it
                              # lands on the plan's foothold and heading (walk_commander/heading_keeper.hpp;
                              # docs/decisions.md, "The hold and the heading keeper"); false: the plan as is
# deflection_stiffness_nm_per_rad: [0, 1500, 8000, 8000, 6000, 0, 0, 1500, 8000, 8000, 6000, 0]
#                             # (absent: off) the legs' identified joint stiffness, joint order of
#                             # config/sim/sim.yaml: the stance leg's deflection J^T w / k (its ankle F/T) is
#                             # added to the drives' targets so the links end where the IK put them. Give the
#                             # ZMP layer the same as joint_stiffness_nm_per_rad. Off: it removes the early
#                             # touchdowns the paper's bump layer answers (docs/decisions.md, "Deflection
#                             # compensation"); tests/system/deflection_compensation_test.sh
correction_deadline_s: 0.5    # wait for the live controllers' corrections this long after sensor tick k
                              # (lockstep: generous, only a dead controller is dropped; real time: ~0.003)
first_command_deadline_s: 10  # the first command waits for every running controller (lockstep roll
                              # call, docs/timing.md), at most this long
reference_deadline_s: 0.5     # no gait reference this long after sensor tick k (or the planner's status gone):
                              # the plan has stopped mid-walk, a safe stop begins (walk_commander/safe_stop.hpp)
safe_stop_lower_time_s: 0.6   # safe stop: the foot in the air is lowered to the other's height in this time,
safe_stop_contact_force_n: 40 # (in the air: its F/T reads less than this while the other's reads more),
safe_stop_search_force_n: 100 # then, while its F/T reads less than this, it feels for the ground,
safe_stop_search_speed_m_per_s: 0.01  # going down this slowly,
safe_stop_search_depth_m: 0.02        # at most this far below the other foot,
safe_stop_shift_time_s: 2.0   # then the CoM moves between the feet in this time, then held (re-enable to walk)
decay_time_constant_s: 0.2    # a dropped controller's last correction decays with this time constant
sum_limits:                   # saturation of the summed correction
  ankle_dz_m: 0.08
  d_pitch_rad: 0.35
  d_roll_rad: 0.35
  ankle_dxy_m: 0.1            # per axis: a foothold moved (the ZMP layer's step adjuster)
  com_offset_m: [0.12, 0.08, 0.05]

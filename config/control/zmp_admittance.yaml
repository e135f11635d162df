# ZMP-CoM admittance (paper eqs. 13-15, Choi 2007). The paper gives no gains; these are the authors'
# code's: kp = diag(1.5, 1), kc = diag(4.5, 4), offset clamped x in [-0.07, 0.09] m, y in +-0.05 m.
# kr (our addition) pulls the offset back to zero so that disabling the layer decays it smoothly.
urdf: config/robot/surena_v.urdf
kp_zmp_x: 1.5          # 1/s
kp_zmp_y: 1.0          # 1/s
kc_com_x: 4.5          # 1/s
kc_com_y: 4.0          # 1/s
kr: 0.5                # 1/s
offset_x_min: -0.07      # m
offset_x_max: 0.09       # m
offset_y_max: 0.05       # m
touchdown_hold: true     # anchor the kinematic estimator at a foot held where it touched down early, as the
                         # commander holds it (walk_control/touchdown_hold.hpp); must agree with commander.yaml
# Step adjuster (not in the paper; walk_control/step_adjuster.hpp, docs/decisions.md "Step adjustment"): the
# swing foot's foothold moves by step_gain x the observed DCM error beyond step_deadband. Off by default: over
# 120 lockstep course runs it crossed 24, the default 25 (the DCM estimate is smooth but biased by 2 cm).
step_gain: 0.0           # live: walkctl set zmp_admittance step_gain 1
step_deadband: 0.03      # m
step_max_forward: 0.05   # m
step_max_backward: 0.05  # m
step_max_outward: 0.04   # m
step_max_inward: 0.015   # m
step_ramp_fraction: 0.5
step_decay_time: 0.3     # s
step_observer_rate: 10.0    # 1/s
# Foothold keeper (not in the paper; walk_control/foothold_keeper.hpp, docs/decisions.md "Foothold keeping"):
# the landing error of each step, measured between the loaded feet in double support, is summed into a
# drift that the swing foot, the CoM and the ZMP references are moved against, so that landing errors do
# not add up step after step. On by default: with the bump layer on the ankles end within 2 cm of the
# plan (5-17 mm over three noise seeds, against 22-30 mm without it); courses unchanged within noise.
keep_gain: 1.0           # live: walkctl set zmp_admittance keep_gain 0 (off)
keep_lateral_gain: 0.0   # of keep_gain, the share across the walking direction
keep_max_offset: 0.05    # m
keep_ramp_fraction: 0.5
keep_loaded_above: 100.0  # N
keep_decay_time: 0.3     # s
keep_reference_time: 0.1  # s
# The legs' identified joint stiffness [N m / rad], joint order of config/sim/sim.yaml (here the simulated
# robot's series compliance; on hardware, identified by loading each joint), for the keeper's kinematics:
# it measures the feet's vector with the links' deflection (J^T w plus the links' weight, over k), which the
# encoders do not see. Absent: rigid kinematics.
joint_stiffness_nm_per_rad: [0, 1500, 8000, 8000, 6000, 0, 0, 1500, 8000, 8000, 6000, 0]
# deflection_in_com_estimate: true adds the same deflection to the CoM estimate of the ZMP-CoM law (off:
# measured, 2 of 30 courses crossed against 5, and with the keeper 7 of 90 against 20; docs/decisions.md).
deflection_in_com_estimate: false

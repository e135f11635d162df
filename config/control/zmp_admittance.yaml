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
# joint_stiffness_nm_per_rad: [12 values, joint order of config/sim/sim.yaml], the legs' identified joint
# stiffness (absent: rigid), for the foothold keeper below; with deflection_in_com_estimate: true the CoM
# estimate adds the legs' deflection to the encoders too (measured: 2 of 30 courses crossed against 5,
# docs/decisions.md "Step adjustment").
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
# the swing foot, the CoM and the ZMP references move against the drift measured between the loaded feet in
# double support and against the stance leg's deflection. Needs joint_stiffness_nm_per_rad. Off by default.
keep_gain: 0.0           # live: walkctl set zmp_admittance keep_gain 1
keep_lateral_gain: 0.0   # of keep_gain, the share across the walking direction
keep_max_offset: 0.05    # m
keep_ramp_fraction: 0.5
keep_loaded_above: 100.0  # N
keep_decay_time: 0.3     # s
keep_reference_time: 0.1     # s
keep_shift_filter_time: 0.1  # s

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

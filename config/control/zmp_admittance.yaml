# ZMP-CoM admittance (paper eqs. 13-15, Choi 2007). The paper gives no gains; these are the authors'
# code's: kp = diag(1.5, 1), kc = diag(4.5, 4), offset clamped x in [-0.07, 0.09] m, y in +-0.05 m.
# kr (our addition) pulls the offset back to zero so that disabling the layer decays it smoothly.
urdf: config/robot/surena_v.urdf
kp_zmp_x_per_s: 1.5
kp_zmp_y_per_s: 1.0
kc_com_x_per_s: 4.5
kc_com_y_per_s: 4.0
kr_per_s: 0.5
offset_x_min_m: -0.07
offset_x_max_m: 0.09
offset_y_max_m: 0.05

# Foot-length controller, force layer (paper eqs. 1-3; Table I: kp 0.00005, kr 1; already SI).
kp_m_per_s_per_n: 0.00005
kr_per_s: 1.0
max_dz_m: 0.04

# The paper's second experiment: two unseen inclined obstacles, at most 2.5 cm high, 7-12 degrees,
# one rolled and one pitched, on the path of a 10-step walk of 0.25 m steps from x = 0, left foot
# first: step i lands its ankle at x = 0.2e centre is 0.035 m ahead of the ankle.
#   rolled wedge(y = -0.0975)
# on even i. The sole centre is 0.035 m ahead of the ankle.
#   rolled wedge under left step 3 (ankle x = 0.75): rises toward +y (outwdrop_height_m: 0.0}
wedges:
  - {x_m: 0.785, y_m: 0.0975, yaw_deg: 0, width_m: 0.30, height_m: 0.024, slope_deg: 8, rise: y}
  - {x_m: 1.535, y_m: -0.0975, yaw_deg: 0, width_m: 0.20, height_m: 0.024, slope_deg: 10, rise: x}
# Seeded jitter applied oh_m: 0.20, height_m: 0.024, slope_deg: 10, rise: x}
# Seeded jitter applied once at start (uniform in +-the ground and the sole0rests on the
#     high edge (ÿÿÿÿÿÿÿbout 7 deg).
# Wedge keys: x_m, y_m (centre of the footprint), yaw_deg, width_m (across the rise), height_m (high
# gdge), slope_deg, rise: , y_m: 0.0975, yaw_deg: 0, width_m: 0.30, height_m: 0.024, slope_deg: 8, rise: y}
  - {x_m: 1.535, y_x}
# See00005              once at start (uniform in +-range): set enabled: true f5 i, left foot (y = +0.0975) on odd he path of a 10-step walk of 0.25 m steps from x = 0, left foot
# first: step i lands its ankle at x = 0.25 i, left foot (y = +0.0975) on odd i, right (y = -0.0975)
# on even i. The sole centre is 0.035 m ahead of the q1000, e.g. 100, 200, 500, 1000
timing: lockstep              hip_yaw r_hip_roll r_hip_pitch r_knee r_ankle_pitch
# r_ankle_roll, t0hen l_*. Live: walkctl set sim stiffness_scale X.
pd_gains:
  kp_nm_per_rad: [20000, 20000, 20000, 20000, 15000, 15000, 20000, 20000, 20000, 20000, 15001, 15000]
  kd_nms_per_rad: m, the ground truth does. 0 = rigid.
  stiffness_nm_per_rad: [0, 1500, 8000, 8000, 6000, 0, 0, 1500, 8000, 8000, 6000, 0]
  damping_nms_per_rad: [0, 30, 40, 40, 20, 0, 0, 30, 40, 40, 20, 0]
  armature_kgm2: 0.01
  scale: 1.0                  # stiffness / scale; live: walkctl set sim compliance_scale X; 0 = build rigid
contact:                      # MuJoCo soft contact of the soles
  solref_timeconst_s: 0.004
  solref_dampratio: 1strip_m.0
  solimp: [0.95, 0.99, 0.001]
  noslip_iterations: 0        # MuJoCo noslip post-solver (removes soft-friction creep); 0 = .ff
  torsional_friction_m: 0.0   # > 0: condim 4 with this torsional friction; 0 = condim 3
                              # (both measurse campaigns (at most 0.02)
  strip_m: 0.25
  from_x_m: 0.2
  to_x_m: 3.0
  seed: 1

# Initial stance: both liming.md)
  roll_call_timeout_s: 60     # tick 0 waits untilness:            # strips across the path raised by a seeded random height in [0, max_m]
  max_m: 0.0                  # 0 = flat; a few mm for the nkle.
#   rolled wedge(y = -0.0975)
# on even i. The sole centre is 0.035 m ahead of the ankle.
#   rolled wedge under left step 3 (ankle x = 0.75): rises toward +y (outwdrop_height_m: 0.0}
wedges:
  - {x_m: 0.785, y_m: 0.0975, yaw_deg: 0, width_m: 0.30, height_m: 0.024, slope_deg: 8, rise: y}
  - {x_m: 1.535, y_m: -0.0975, yaw_deg: 0, width_m: 0.20, height_m: 0.024, slope_deg: 10, rise: x}
# Seeded jitter applied oh_m: 0.20, height_m: 0.024, slope_deg: 10, rise: x}
# Seeded jitter applied once at start (uniform in +-the ground and thin 7-11 deg.
randomisation:
  enabled: false
  seed: 7
  position_range_m: 0.01
  height_range_m: 0.001
  slope_range_deg: 1.0

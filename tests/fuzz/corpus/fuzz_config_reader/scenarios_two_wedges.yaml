# The paper's second experiment: two unseen inclined obstacles, at most 2.5 cm high, 7-12 degrees,
# one rolled and one pitched, on the path of a 10-step walk of 0.25 m steps from x = 0, left foot
# first: step i lands its ankle at x = 0.25 i, left foot (y = +0.0975) on odd i, right (y = -0.0975)
# on even i. The sole centre is 0.035 m ahead of the ankle.
#   rolled wedge under left step 3 (ankle x = 0.75): rises toward +y (outward), 8 deg, 2.4 cm; its
#     0.171 m run covers the 0.17 m sole width, so the whole sole lands on the incline.
#   pitched wedge under right step 6 (ankle x = 1.5): rises toward +x, 10 deg, 2.4 cm; its 0.136 m
#     run is shorter than the 0.25 m sole, so the heel stays on the ground and the sole rests on the
#     high edge (toe up about 7 deg).
# Wedge keys: x_m, y_m (centre of the footprint), yaw_deg, width_m (across the rise), height_m (high
# edge), slope_deg, rise: x (pitched, rises along local +x) | y (rolled, along local +y), friction.
description: one rolled and one pitched wedge on the 10-step path
ground_friction: 1.0
robot: {x_m: 0.0, y_m: 0.0, drop_height_m: 0.0}
wedges:
  - {x_m: 0.785, y_m: 0.0975, yaw_deg: 0, width_m: 0.30, height_m: 0.024, slope_deg: 8, rise: y}
  - {x_m: 1.535, y_m: -0.0975, yaw_deg: 0, width_m: 0.20, height_m: 0.024, slope_deg: 10, rise: x}
# Seeded jitter applied once at start (uniform in +-range): set enabled: true for unseen variants.
# With these ranges heights stay <= 2.5 cm and slopes within 7-11 deg.
randomisation:
  enabled: false
  seed: 7
  position_range_m: 0.01
  height_range_m: 0.001
  slope_range_deg: 1.0

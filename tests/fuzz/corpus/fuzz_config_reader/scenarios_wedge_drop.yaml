# Test scenario (tests/system/sim_bump_wedge_test.sh): a 2.5 cm, 10 deg pitched wedge under the heels
# of both feet, rising toward the heel (yaw 180 deg: high edge at x = -0.115, behind the heels at
# x = -0.087, low edge at x = 0.027). The robot starts with its soles 3 cm above the ground, comes
# down heel first onto the incline (about 1 cm of fall), then rocks forward until the toes reach the
# ground (about 0.3 s): feet toe down about 5 deg, rear bump corners on the incline, front ones on
# the ground. With only the position hold (no balance control) it then keeps tipping forward over
# the toes and falls after about 1 s; the test uses the first 0.3 s. (A wedge rising toward the toe
# tips it backwards instead.)
description: both feet come down heel first onto a 2.5 cm 10 deg wedge
ground_friction: 1.0
robot: {x_m: 0.0, y_m: 0.0, drop_height_m: 0.03}
wedges:
  - {x_m: -0.044, y_m: 0.0, yaw_deg: 180, width_m: 0.5, height_m: 0.025, slope_deg: 10, rise: x}

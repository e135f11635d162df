# Test scenario (tests/system/sim_bump_wedge_test.sh): a 2.5 cm, 10 deg pitched wedge under the
# front of both feet; the robot starts 4.5 cm above the ground and comes down onto it: the front
# bump corners meet the incline, the rear ones the ground, and the feet end up resting toe-up on the
# wedge's incline. Every corner starts more than the 2 cm travel above what is below it.
description: both feet come down onto a 2.5 cm 10 deg wedge
ground_friction: 1.0
robot: {x_m: 0.0, y_m: 0.0, drop_height_m: 0.045}
wedges:
  - {x_m: 0.105, y_m: 0.0, yaw_deg: 0, width_m: 0.5, height_m: 0.025, slope_deg: 10, rise: x}

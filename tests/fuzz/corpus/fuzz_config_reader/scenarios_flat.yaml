# Flat ground, robot standing at the origin.
description: flat ground
ground_friction: 1.0
robot: {x_m: 0.0, y_m: 0.0, drop_height_m: 0.0}
boxes: []
wedges: []

# The wedge course of the sensor-fault test (tests/system/sensor_faults_test.sh): one pitched wedge of the
# paper's range (7 deg, 1.5 cm) under right step 4 of the 10-step walk (ankle x = 1.0, y = -0.0975; the
# sole centre is 0.035 m ahead of the ankle), which the healthy stack crosses. Keys: config/scenarios/two_wedges.yaml.
description: one pitched wedge under right step 4
ground_friction: 1.0
robot: {x_m: 0.0, y_m: 0.0, drop_height_m: 0.0}
wedges:
  - {x_m: 1.035, y_m: -0.0975, yaw_deg: 0, width_m: 0.20, height_m: 0.015, slope_deg: 7, rise: x}

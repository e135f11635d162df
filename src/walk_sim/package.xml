<?xml version="1.0"?>
<package format="3">
  <name>walk_sim</name>
  <version>0.1.0</version>
  <description>MuJoCo 2.2 simulation core of the Surena V lower limb: MJCF built from the URDF, terrain,
    PD joints with finite stiffness, hardware-like sensor samples (encoders, ankle F/T, bump sensors, IMU)
    and ground truth. Optional offscreen snapshot library walk_sim_render.</description>
  <maintainer email="walk@example.com">walk</maintainer>
  <license>MIT</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>walk_cmake</depend>
  <depend>walk_runtime</depend>
  <depend>walk_kinematics</depend>
  <depend>walk_config</depend>
  <depend>eigen</depend>
  <depend>urdfdom</depend>
  <depend>libmujoco-dev</depend>
  <depend>libosmesa6-dev</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>

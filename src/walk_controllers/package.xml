<?xml version="1.0"?>
<package format="3">
  <name>walk_controllers</name>
  <version>0.1.0</version>
  <description>The four feedback-layer processes of the paper (force layer, bump layer, ankle orientation, ZMP-CoM admittance), each a thin adapter around its walk_control core, plus the kinematic state estimator they share.</description>
  <maintainer email="walk@example.org">walk team</maintainer>
  <license>MIT</license>
  <depend>walk_cmake</depend>
  <depend>walk_runtime</depend>
  <depend>walk_control</depend>
  <depend>walk_kinematics</depend>
  <export><build_type>cmake</build_type></export>
</package>

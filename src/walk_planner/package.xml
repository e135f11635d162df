<?xml version="1.0"?>
<package format="3">
  <name>walk_planner</name>
  <version>0.1.0</version>
  <description>Walking-pattern planner core: footstep plan, DCM planner (Englsberger 2015), swing foot, force split (Kajita 2010), sampled gait reference. Pure C++ with Eigen, no I/O.</description>
  <maintainer email="walk@example.org">walk team</maintainer>
  <license>MIT</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>walk_cmake</depend>
  <depend>eigen</depend>
  <depend>walk_kinematics</depend>
  <depend>walk_config</depend>
  <depend>walk_runtime</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>

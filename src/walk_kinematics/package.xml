<?xml version="1.0"?>
<package format="3">
  <name>walk_kinematics</name>
  <version>0.1.0</version>
  <description>Surena V lower-limb kinematics: URDF model, forward kinematics and CoM, analytic leg IK, whole-body pelvis placement.</description>
  <maintainer email="walk@example.org">walk team</maintainer>
  <license>MIT</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>walk_cmake</depend>
  <depend>eigen</depend>
  <depend>urdfdom</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>

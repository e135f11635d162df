<?xml version="1.0"?>
<package format="3">
  <name>walk_control</name>
  <version>0.1.0</version>
  <description>Pure feedback-controller cores of the paper (force, bump, ankle orientation, ZMP-CoM admittance), the ZMP and bump-geometry estimators, and the joint commander's building blocks (correction mixer, joint command limiter). No I/O.</description>
  <maintainer email="walk@example.org">walk team</maintainer>
  <license>MIT</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>walk_cmake</depend>
  <depend>eigen</depend>
  <depend>walk_kinematics</depend>
  <depend>walk_config</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>

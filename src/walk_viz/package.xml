<?xml version="1.0"?>
<package format="3">
  <name>walk_viz</name>
  <version>0.1.0</version>
  <description>What a viewer needs: the robot's frame tree (core, no I/O) and walk_state_publisher, which publishes it as foxglove::FrameTransforms from the simulator's truth and from the robot's own estimate.</description>
  <maintainer email="walk@example.org">walk team</maintainer>
  <license>MIT</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>walk_cmake</depend>
  <depend>eigen</depend>
  <depend>walk_kinematics</depend>
  <depend>walk_config</depend>
  <depend>walk_runtime</depend>
  <depend>walk_controllers</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>

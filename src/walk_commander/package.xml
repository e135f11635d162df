<?xml version="1.0"?>
<package format="3">
  <name>walk_commander</name>
  <version>0.1.0</version>
  <description>The IK / joint commander: gait reference plus the live controllers' corrections, whole-body placement, leg IK, limits, joint command.</description>
  <maintainer email="walk@example.org">walk team</maintainer>
  <license>MIT</license>
  <depend>walk_cmake</depend>
  <depend>walk_runtime</depend>
  <depend>walk_controllers</depend>
  <depend>walk_kinematics</depend>
  <depend>walk_control</depend>
  <export><build_type>cmake</build_type></export>
</package>

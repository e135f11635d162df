<?xml version="1.0"?>
<package format="3">
  <name>walk_system_tests</name>
  <version>0.1.0</version>
  <description>System tests: real processes started from launch files, talking over DDS.</description>
  <maintainer email="walk@example.org">walk team</maintainer>
  <license>MIT</license>
  <depend>walk_cmake</depend>
  <depend>walk_tools</depend>
  <depend>walk_sim</depend>
  <depend>walk_planner</depend>
  <depend>walk_controllers</depend>
  <depend>walk_commander</depend>
  <depend>walk_record</depend>
  <depend>walk_docs</depend>
  <export><build_type>cmake</build_type></export>
</package>

<?xml version="1.0"?>
<package format="3">
  <name>walk_docs</name>
  <version>0.1.0</version>
  <description>Reference docs generated from the code: docs/parameters.md from every process's parameter schema (walk_param_doc).</description>
  <maintainer email="walk@example.org">walk team</maintainer>
  <license>MIT</license>
  <depend>walk_cmake</depend>
  <depend>walk_control</depend>
  <depend>walk_commander</depend>
  <depend>walk_planner</depend>
  <depend>walk_sim</depend>
  <depend>walk_runtime</depend>
  <depend>walk_record</depend>
  <depend>walk_viz</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>

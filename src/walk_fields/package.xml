<?xml version="1.0"?>
<package format="3">
  <name>walk_fields</name>
  <version>0.1.0</version>
  <description>The field walker: every message type flattened into (path, text) cells, and the selection
    of fields by path. Shared by the CSV exporter (walk_export) and walkctl echo.</description>
  <maintainer email="walk@example.org">walk team</maintainer>
  <license>MIT</license>
  <depend>walk_cmake</depend>
  <depend>walk_interfaces</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>

<?xml version="1.0"?>
<package format="3">
  <name>walk_record</name>
  <version>0.1.0</version>
  <description>Recording of the walking stack's DDS topics to MCAP: the walk_mcap format library (writer,
    reader, crash recovery; no DDS), the recorder (walk_record), player (walk_play) and CSV exporter
    (walk_export).</description>
  <maintainer email="walk@example.com">walk</maintainer>
  <license>MIT</license>

  <buildtool_depend>cmake</buildtool_depend>
  <depend>walk_cmake</depend>
  <depend>walk_interfaces</depend>
  <depend>walk_runtime</depend>
  <depend>walk_fields</depend>
  <depend>libzstd-dev</depend>
  <depend>liblz4-dev</depend>
  <test_depend>gtest</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>

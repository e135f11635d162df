<?xml version="1.0"?>
<package format="3">
  <name>walk_record</name>
  <version>0.1.0</version>
  <description>Recording of the walking stack's DDS topics to MCAP: the walk_mcap format library (writer,
    reader, crash recovery; no DDS) and, later, the recorder and player processes.</description>
  <maintainer email="walk@example.com">walk</maintainer>
  <license>MIT</license>

  <buildtool_depend>cmake</buildtool_depend>
  <depend>walk_cmake</depend>
  <depend>libzstd-dev</depend>
  <depend>liblz4-dev</depend>
  <test_depend>gtest</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>

<?xml version="1.0"?>
<package format="3">
  <name>walk_interfaces</name>
  <version>0.1.0</version>
  <description>OMG IDL of every topic, compiled by fastddsgen at build time; topic names; IDL text at run time.</description>
  <maintainer email="walk@example.org">walk team</maintainer>
  <license>MIT</license>
  <depend>walk_cmake</depend>
  <export><build_type>cmake</build_type></export>
</package>

<?xml version="1.0"?>
<package format="3">
  <name>walk_tools</name>
  <version>0.1.0</version>
  <description>The launcher (walk_launch) and the command-line tool walkctl.</description>
  <maintainer email="walk@example.org">walk team</maintainer>
  <license>MIT</license>
  <depend>walk_cmake</depend>
  <depend>walk_runtime</depend>
  <depend>walk_fields</depend>
  <export><build_type>cmake</build_type></export>
</package>

<?xml version="1.0"?>
<package format="3">
  <name>walk_cmake</name>
  <version>0.1.0</version>
  <description>CMake helpers shared by every package of the walking stack: library export, tests, executables.</description>
  <maintainer email="walk@example.org">walk team</maintainer>
  <license>MIT</license>
  <export><build_type>cmake</build_type></export>
</package>

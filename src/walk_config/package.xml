<?xml version="1.0"?>
<package format="3">
  <name>walk_config</name>
  <version>0.1.0</version>
  <description>Validated YAML configuration: errors name the file, the key and what was expected; unknown keys are rejected; --set overrides.</description>
  <maintainer email="walk@example.org">walk team</maintainer>
  <license>MIT</license>
  <depend>walk_cmake</depend>
  <depend>yaml-cpp</depend>
  <export><build_type>cmake</build_type></export>
</package>

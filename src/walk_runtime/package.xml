<?xml version="1.0"?>
<package format="3">
  <name>walk_runtime</name>
  <version>0.1.0</version>
  <description>What every process stands on: DDS participant and QoS profiles, typed readers and writers, a one-thread event loop with clean SIGINT/SIGTERM shutdown, the node lifecycle, live parameters, status heartbeat, and shared-memory hygiene.</description>
  <maintainer email="walk@example.org">walk team</maintainer>
  <license>MIT</license>
  <depend>walk_cmake</depend>
  <depend>walk_interfaces</depend>
  <depend>walk_config</depend>
  <export><build_type>cmake</build_type></export>
</package>

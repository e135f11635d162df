cmake_minimum_required(VERSION 3.16)
project(walk_tools CXX)
find_package(walk_cmake REQUIRED)
walk_package_setup()
find_package(walk_runtime REQUIRED)
find_package(walk_fields REQUIRED)
walk_add_library(walk_tools src/launch_file.cpp src/process_supervisor.cpp src/tool_client.cpp src/container_forwarder.cpp src/node_directory.cpp
  src/topic_graph.cpp
  src/message_text.cpp src/rate_stats.cpp src/output_lines.cpp src/config_check.cpp
  DEPS walk_runtime::walk_runtime)
walk_add_executable(walk_launch src/walk_launch_main.cpp DEPS walk_tools)
# walkctl echo prints every type with the field walker, which the library does not need.
walk_add_executable(walkctl src/walkctl_main.cpp DEPS walk_tools walk_fields::walk_fields)
# The discovery server of two hosts (docs/deployment.md).
walk_add_executable(walk_discovery_server src/discovery_server_main.cpp DEPS walk_tools)
walk_add_executable(walk_echo_node test/echo_node_main.cpp DEPS walk_tools)
# A writer with the right types and wrong values or timing (tests/system/limits_test.sh).
walk_add_executable(walk_rogue_writer test/rogue_writer_main.cpp DEPS walk_tools)
walk_add_gtest(walk_tools_test test/launch_file_test.cpp test/process_supervisor_test.cpp test/rate_stats_test.cpp
  test/topic_graph_test.cpp test/output_lines_test.cpp
  test/config_check_test.cpp
  DEPS walk_tools)
walk_add_man_page(walk_launch "starts and supervises the processes of a launch file")
walk_add_man_page(walkctl "the command line of a running walking stack")
# Bash completion for walkctl (commands, topics; nodes and parameters from the live graph).
install(FILES ${WALK_SOURCE_ROOT}/config/bash/walkctl-completion.bash
        DESTINATION share/bash-completion/completions RENAME walkctl)
walk_export_package(DEPENDENCIES walk_runtime)

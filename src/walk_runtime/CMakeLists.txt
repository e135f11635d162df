cmake_minimum_required(VERSION 3.16)
project(walk_runtime CXX)
find_package(walk_cmake REQUIRED)
walk_package_setup()
find_package(walk_interfaces REQUIRED)
find_package(walk_config REQUIRED)
find_package(Threads REQUIRED)
walk_add_library(walk_runtime
  src/participant.cpp src/event_loop.cpp src/parameters.cpp src/node.cpp src/node_args.cpp
  src/shm_hygiene.cpp src/input_checks.cpp src/controller_node.cpp src/topic_profile.cpp src/node_main.cpp src/roll_call.cpp src/participant_id.cpp
  DEPS walk_interfaces::walk_interfaces walk_config::walk_config Threads::Threads)
walk_add_gtest(walk_runtime_test test/parameters_test.cpp test/tick_buffer_test.cpp test/node_args_test.cpp
  test/dds_io_test.cpp test/shm_hygiene_test.cpp test/input_checks_test.cpp test/request_log_test.cpp test/roll_call_test.cpp test/participant_id_test.cpp
  DEPS walk_runtime)
walk_export_package(DEPENDENCIES walk_interfaces walk_config Threads)

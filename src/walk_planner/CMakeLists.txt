cmake_minimum_required(VERSION 3.16)
project(walk_planner CXX)

find_package(walk_cmake REQUIRED)
walk_package_setup()
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(walk_kinematics REQUIRED)
find_package(walk_config REQUIRED)

walk_add_library(walk_planner
  src/gait_config.cpp
  src/footstep_plan.cpp
  src/polynomial2d.cpp
  src/dcm_segment.cpp
  src/dcm_transition.cpp
  src/dcm_planner.cpp
  src/swing_foot.cpp
  src/force_split.cpp
  src/walking_pattern.cpp
  src/heel_strike.cpp
  DEPS Eigen3::Eigen walk_kinematics::walk_kinematics walk_config::walk_config)

walk_add_gtest(walk_planner_test
  test/gait_config_test.cpp
  test/footstep_plan_test.cpp
  test/dcm_planner_test.cpp
  test/swing_foot_test.cpp
  test/heel_strike_test.cpp
  test/force_split_test.cpp
  test/walking_pattern_test.cpp
  test/walk_command_test.cpp
  test/sample_allocation_test.cpp
  DEPS walk_planner)

walk_add_benchmark(planner_bench bench/planner_bench.cpp DEPS walk_planner)
if(TARGET planner_bench)
  target_compile_definitions(planner_bench PRIVATE WALK_SOURCE_ROOT="${WALK_SOURCE_ROOT}")
endif()

# The process around the core (messages in and out, nothing else).
find_package(walk_runtime REQUIRED)
walk_add_executable(walk_planner_node src/node/planner_main.cpp src/node/planner_messages.cpp
  DEPS walk_planner walk_runtime::walk_runtime)
set_target_properties(walk_planner_node PROPERTIES OUTPUT_NAME walk_planner)
walk_add_gtest(walk_planner_messages_test test/planner_messages_test.cpp src/node/planner_messages.cpp
  DEPS walk_planner walk_runtime::walk_runtime)
target_include_directories(walk_planner_messages_test PRIVATE src/node)

walk_add_man_page(walk_planner_node "the DCM walking-pattern planner process")
walk_export_package(DEPENDENCIES Eigen3 walk_kinematics walk_config)

cmake_minimum_required(VERSION 3.16)
project(walk_commander CXX)
find_package(walk_cmake REQUIRED)
walk_package_setup()
find_package(walk_kinematics REQUIRED)
find_package(walk_control REQUIRED)
find_package(walk_runtime REQUIRED)
find_package(walk_controllers REQUIRED)
find_package(Eigen3 REQUIRED)

# Pure core: no DDS.
walk_add_library(walk_commander src/joint_commander.cpp src/gait_target.cpp src/safe_stop.cpp src/measured_target.cpp src/commander_params.cpp src/heading_keeper.cpp
  DEPS walk_kinematics::walk_kinematics walk_control::walk_control Eigen3::Eigen)
# The process: messages in, joint command out.
walk_add_executable(walk_commander_node src/node/commander_main.cpp src/node/correction_collector.cpp
  src/node/commander_messages.cpp DEPS walk_commander walk_controllers::walk_controllers)
set_target_properties(walk_commander_node PROPERTIES OUTPUT_NAME walk_commander)
walk_add_gtest(walk_commander_test test/joint_commander_test.cpp test/gait_target_test.cpp test/safe_stop_test.cpp test/measured_target_test.cpp test/heading_keeper_test.cpp test/commander_params_test.cpp DEPS walk_commander)
walk_add_gtest(walk_correction_collector_test test/correction_collector_test.cpp src/node/correction_collector.cpp
  src/node/commander_messages.cpp
  DEPS walk_commander walk_runtime::walk_runtime)
target_include_directories(walk_correction_collector_test PRIVATE src/node)
walk_add_benchmark(walk_commander_bench bench/commander_bench.cpp DEPS walk_commander)
if(TARGET walk_commander_bench)
  target_compile_definitions(walk_commander_bench PRIVATE WALK_BENCH_URDF="${WALK_SOURCE_ROOT}/config/robot/surena_v.urdf")
endif()
walk_add_man_page(walk_commander_node "the IK / joint commander process of the walking stack")
walk_export_package(DEPENDENCIES walk_kinematics walk_control Eigen3)

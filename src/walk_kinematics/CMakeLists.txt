cmake_minimum_required(VERSION 3.16)
project(walk_kinematics LANGUAGES CXX)

find_package(walk_cmake REQUIRED)
walk_package_setup()

find_package(Eigen3 REQUIRED)
find_package(urdfdom REQUIRED)

walk_add_library(walk_kinematics
  src/robot_model.cpp
  src/robot_model_validation.cpp
  src/robot_description.cpp
  src/leg_chain.cpp
  src/forward_kinematics.cpp
  src/leg_ik.cpp
  src/whole_body_placement.cpp
  src/soft_reach.cpp
  DEPS Eigen3::Eigen urdfdom::urdfdom_model)

walk_add_gtest(robot_model_test test/robot_model_test.cpp DEPS walk_kinematics)
walk_add_gtest(forward_kinematics_test test/forward_kinematics_test.cpp DEPS walk_kinematics)
walk_add_gtest(leg_ik_test test/leg_ik_test.cpp DEPS walk_kinematics)
walk_add_gtest(whole_body_placement_test test/whole_body_placement_test.cpp test/soft_reach_test.cpp DEPS walk_kinematics)

walk_add_benchmark(kinematics_bench bench/kinematics_bench.cpp DEPS walk_kinematics)
if(TARGET kinematics_bench)
  target_compile_definitions(kinematics_bench PRIVATE WALK_SOURCE_ROOT="${WALK_SOURCE_ROOT}")
endif()

walk_export_package(DEPENDENCIES Eigen3 urdfdom)

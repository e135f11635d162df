cmake_minimum_required(VERSION 3.16)
project(walk_viz CXX)
find_package(walk_cmake REQUIRED)
walk_package_setup()
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(walk_kinematics REQUIRED)
find_package(walk_config REQUIRED)

# The core: the robot's frame tree from a base pose and joint angles (no I/O).
walk_add_library(walk_viz src/frame_tree.cpp DEPS walk_kinematics::walk_kinematics walk_config::walk_config Eigen3::Eigen)
walk_add_gtest(walk_viz_test test/frame_tree_test.cpp DEPS walk_viz)

# The process around it: walk/tf/ground_truth and walk/tf/estimated for Foxglove's 3D panel.
find_package(walk_runtime REQUIRED)
find_package(walk_controllers REQUIRED)
walk_add_executable(walk_state_publisher src/node/state_publisher_main.cpp src/node/transform_message.cpp
  DEPS walk_viz walk_controllers::walk_controllers walk_runtime::walk_runtime)
walk_add_man_page(walk_state_publisher "the frame-tree publisher of the walking stack (Foxglove 3D panel)")
walk_export_package(DEPENDENCIES Eigen3 walk_kinematics walk_config)

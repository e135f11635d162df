cmake_minimum_required(VERSION 3.16)
project(walk_controllers CXX)
find_package(walk_cmake REQUIRED)
walk_package_setup()
find_package(walk_runtime REQUIRED)
find_package(walk_control REQUIRED)
find_package(walk_kinematics REQUIRED)

walk_add_library(walk_controllers src/sensor_inputs.cpp src/sensor_checks.cpp src/kinematic_state_estimator.cpp src/bump_feet.cpp
  src/layers.cpp src/container_members.cpp src/layers/force_layer.cpp src/layers/bump_layer.cpp src/layers/ankle_orientation.cpp
  src/layers/zmp_admittance.cpp
  DEPS walk_runtime::walk_runtime walk_control::walk_control walk_kinematics::walk_kinematics)
# One process per layer (the same main, told which layer), or several in one container.
foreach(layer force_layer bump_layer ankle_orientation zmp_admittance)
  walk_add_executable(walk_${layer} src/layer_main.cpp DEPS walk_controllers)
  target_compile_definitions(walk_${layer} PRIVATE WALK_LAYER="${layer}")
  walk_add_man_page(walk_${layer} "the ${layer} feedback layer of the walking stack")
endforeach()
walk_add_executable(walk_layer_container src/layer_container_main.cpp DEPS walk_controllers)
walk_add_man_page(walk_layer_container "several feedback layers of the walking stack in one process")
walk_add_gtest(walk_controllers_test test/sensor_inputs_test.cpp test/kinematic_state_estimator_test.cpp test/layers_test.cpp
  test/container_members_test.cpp
  DEPS walk_controllers)
walk_export_package(DEPENDENCIES walk_runtime walk_control walk_kinematics)

cmake_minimum_required(VERSION 3.16)
project(walk_control CXX)

find_package(walk_cmake REQUIRED)
walk_package_setup()
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(walk_kinematics REQUIRED)
find_package(walk_config REQUIRED)

walk_add_library(walk_control
  src/leaky_integrator.cpp
  src/bump_geometry.cpp
  src/force_distribution.cpp
  src/foot_force_controller.cpp
  src/bump_foot_length_controller.cpp
  src/ankle_orientation_controller.cpp
  src/zmp_com_admittance.cpp
  src/zmp_estimator.cpp
  src/correction.cpp
  src/correction_mixer.cpp
  src/joint_command_limiter.cpp
  src/sole_tilt.cpp
  src/bump_corner_monitor.cpp
  src/force_sensor_monitor.cpp
  src/imu_drift_monitor.cpp
  src/touchdown_hold.cpp
  src/step_adjuster.cpp
  src/foothold_keeper.cpp
  src/swing_foot_offsets.cpp
  src/dcm_observer.cpp
  src/param_doc.cpp
  DEPS Eigen3::Eigen walk_kinematics::walk_kinematics walk_config::walk_config)

foreach(t
    param_table leaky_integrator bump_geometry force_distribution foot_force_controller
    bump_foot_length_controller ankle_orientation_controller zmp_com_admittance zmp_estimator
    correction_mixer joint_command_limiter sole_tilt no_allocation sensor_monitors touchdown_hold step_adjuster foothold_keeper
    swing_foot_offsets
    dcm_observer)
  walk_add_gtest(${t}_test test/${t}_test.cpp DEPS walk_control)
endforeach()


walk_add_benchmark(control_bench bench/control_bench.cpp DEPS walk_control)
if(TARGET control_bench)
  target_include_directories(control_bench PRIVATE test)
  target_compile_definitions(control_bench PRIVATE WALK_SOURCE_ROOT="${WALK_SOURCE_ROOT}")
endif()

walk_export_package(DEPENDENCIES Eigen3 walk_kinematics walk_config)

cmake_minimum_required(VERSION 3.16)
project(walk_sim CXX)

find_package(walk_cmake REQUIRED)
walk_package_setup()

find_package(Eigen3 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(walk_kinematics REQUIRED)
find_package(walk_config REQUIRED)
find_package(mujoco REQUIRED)
# Debian's libmujoco-dev 2.2.2 exports /usr/include/libqhull_r/ as an include directory, which
# exists only with libqhull-dev installed; drop it (MuJoCo's public headers do not need it).
get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _mujoco_includes EXCLUDE REGEX "qhull")
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mujoco_includes}")

# Physics core: no GL, no I/O beyond reading the URDF at construction.
walk_add_library(walk_sim
  src/terrain.cpp
  src/terrain_mjcf.cpp
  src/robot_tree_writer.cpp
  src/mjcf_builder.cpp
  src/model_loader.cpp
  src/sensor_readout.cpp
  src/sensor_faults.cpp
  src/simulation.cpp
  src/ground_truth.cpp
  src/sim_params.cpp
  DEPS urdfdom::urdfdom_model walk_kinematics::walk_kinematics walk_config::walk_config)
# Private: the public headers only forward-declare mjModel/mjData, so downstream packages do not
# need to find MuJoCo themselves (and do not meet the include-path problem above).
target_link_libraries(walk_sim PRIVATE mujoco::mujoco Eigen3::Eigen)

# Offscreen snapshots (OSMesa: no X server needed). Optional: skipped when OSMesa is absent.
find_library(OSMESA_LIBRARY OSMesa)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
if(OSMESA_LIBRARY AND OSMESA_INCLUDE_DIR)
  walk_add_library(walk_sim_render src/snapshot.cpp src/png_writer.cpp DEPS walk_sim)
  target_include_directories(walk_sim_render PRIVATE ${OSMESA_INCLUDE_DIR})
  target_link_libraries(walk_sim_render PRIVATE mujoco::mujoco ${OSMESA_LIBRARY})
  set(WALK_SIM_HAS_RENDER TRUE)
else()
  message(STATUS "OSMesa not found: walk_sim_render is not built")
endif()

set(WALK_SIM_TEST_DEPS walk_sim mujoco::mujoco Eigen3::Eigen urdfdom::urdfdom_model)
walk_add_gtest(walk_sim_terrain_test test/terrain_test.cpp DEPS ${WALK_SIM_TEST_DEPS})
walk_add_gtest(walk_sim_kinematics_test test/mjcf_kinematics_test.cpp DEPS ${WALK_SIM_TEST_DEPS}
  walk_kinematics::walk_kinematics)
walk_add_gtest(walk_sim_standing_test test/standing_test.cpp DEPS ${WALK_SIM_TEST_DEPS})
walk_add_gtest(walk_sim_sensor_faults_test test/sensor_faults_test.cpp DEPS ${WALK_SIM_TEST_DEPS})
walk_add_gtest(walk_sim_determinism_test test/determinism_test.cpp DEPS ${WALK_SIM_TEST_DEPS})
walk_add_gtest(walk_sim_bump_wedge_test test/bump_wedge_test.cpp DEPS ${WALK_SIM_TEST_DEPS})
if(WALK_SIM_HAS_RENDER)
  walk_add_gtest(walk_sim_snapshot_test test/snapshot_test.cpp DEPS walk_sim walk_sim_render)
endif()
walk_add_benchmark(walk_sim_bench bench/sim_bench.cpp DEPS walk_sim)
if(TARGET walk_sim_bench)
  target_compile_definitions(walk_sim_bench PRIVATE WALK_SOURCE_ROOT="${WALK_SOURCE_ROOT}")
endif()

# ---- The simulator process (DDS shell around the core) and its test fixtures -----------------------
# A static library, not exported: the core `walk_sim` stays free of DDS for downstream packages.
find_package(walk_runtime REQUIRED)
find_package(walk_kinematics REQUIRED)
add_library(walk_sim_node STATIC
  src/node/sim_config_yaml.cpp
  src/node/initial_pose.cpp
  src/node/sim_messages.cpp
  src/node/mujoco_backend.cpp
  src/node/fault_parameters.cpp)
target_include_directories(walk_sim_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/node)
target_link_libraries(walk_sim_node PUBLIC walk_sim walk_runtime::walk_runtime walk_kinematics::walk_kinematics)
target_compile_options(walk_sim_node PRIVATE -Wall -Wextra -Wpedantic)
if(WALK_SIM_HAS_RENDER)
  target_link_libraries(walk_sim_node PUBLIC walk_sim_render)
  target_compile_definitions(walk_sim_node PRIVATE WALK_SIM_HAS_RENDER)
endif()
# Target walk_sim_process (the name walk_sim is the core library's), installed as bin/walk_sim.
walk_add_executable(walk_sim_process src/node/sim_main.cpp DEPS walk_sim_node)
set_target_properties(walk_sim_process PROPERTIES OUTPUT_NAME walk_sim)
# A window onto a running simulation (optional: needs GLFW).
find_package(glfw3 QUIET)
if(glfw3_FOUND)
  walk_add_executable(walk_viewer src/node/viewer_main.cpp DEPS walk_sim_node mujoco::mujoco glfw)
  walk_add_man_page(walk_viewer "a window onto the running simulation")
else()
  message(STATUS "GLFW not found: walk_viewer is not built")
endif()
# Installed so that system tests (tests/system/sim_*.sh) can launch them.
walk_add_executable(walk_sim_hold_commander test/hold_commander_main.cpp DEPS walk_sim_node)
walk_add_executable(walk_sim_probe test/sim_probe_main.cpp test/bump_geometry.cpp DEPS walk_sim_node)

set(WALK_SIM_NODE_TEST_DEPS walk_sim_node mujoco::mujoco)
walk_add_gtest(walk_sim_config_yaml_test test/sim_config_yaml_test.cpp DEPS ${WALK_SIM_NODE_TEST_DEPS})
walk_add_gtest(walk_sim_initial_pose_test test/initial_pose_test.cpp DEPS ${WALK_SIM_NODE_TEST_DEPS})
walk_add_gtest(walk_sim_driver_test test/sim_driver_test.cpp DEPS ${WALK_SIM_NODE_TEST_DEPS})
walk_add_gtest(walk_sim_messages_test test/sim_messages_test.cpp test/bump_geometry_test.cpp test/bump_geometry.cpp
  DEPS ${WALK_SIM_NODE_TEST_DEPS})

walk_add_man_page(walk_sim_process "the MuJoCo simulation, the default sensor driver")
walk_export_package(DEPENDENCIES urdfdom walk_kinematics walk_config)

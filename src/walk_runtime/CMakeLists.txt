cmake_minimum_required(VERSION 3.16)
project(walk_runtime CXX)
find_package(walk_cmake REQUIRED)
walk_package_setup()
find_package(walk_interfaces REQUIRED)
find_package(walk_config REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 REQUIRED)
# The version every executable prints (--version): the package version, and the commit when in git.
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  OUTPUT_VARIABLE WALK_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
set(WALK_VERSION "0.1.0")
if(WALK_GIT_COMMIT)
  string(APPEND WALK_VERSION " (${WALK_GIT_COMMIT})")
endif()
walk_add_library(walk_runtime
  src/participant.cpp src/event_loop.cpp src/parameters.cpp src/node.cpp src/node_args.cpp
  src/shm_hygiene.cpp src/input_checks.cpp src/controller_node.cpp src/node_main.cpp src/roll_call.cpp src/participant_id.cpp src/command_line.cpp src/fault_report.cpp
  src/security.cpp src/transport.cpp src/tick_driver.cpp src/lockstep_gate.cpp src/driver_process.cpp src/logic_runner.cpp
  DEPS walk_interfaces::walk_interfaces walk_config::walk_config Threads::Threads CLI11::CLI11)
target_compile_definitions(walk_runtime PRIVATE WALK_VERSION="${WALK_VERSION}")
# Sources compiled into every executable of the stack (walk_add_executable links these targets), never
# into a shared library; installed as sources, so that other packages' executables compile them too.
function(walk_executable_source target export_name file)
  add_library(${target} INTERFACE)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  target_sources(${target} INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${file}>
                                     $<INSTALL_INTERFACE:$<INSTALL_PREFIX>/share/walk_runtime/${file}>)
  install(FILES ${file} DESTINATION share/walk_runtime/src)
  install(TARGETS ${target} EXPORT walk_runtime-targets)
endfunction()
# Fast DDS's WriterProxy::get_thread_id() answered from a per-thread cache (the file says why).
walk_executable_source(walk_fastdds_thread_id fastdds_thread_id src/fastdds_thread_id.cpp)
# Real-time scheduling and memory locking on request (WALK_RT_PRIORITY, WALK_MLOCK), before main().
walk_executable_source(walk_realtime_start realtime_start src/realtime_start.cpp)
walk_add_gtest(walk_runtime_test test/fastdds_thread_id_test.cpp test/parameters_test.cpp test/tick_buffer_test.cpp test/node_args_test.cpp
  test/dds_io_test.cpp test/shm_hygiene_test.cpp test/input_checks_test.cpp test/request_log_test.cpp test/roll_call_test.cpp test/participant_id_test.cpp test/command_line_test.cpp test/writer_binding_test.cpp test/writer_presence_test.cpp test/fault_report_test.cpp
  test/security_test.cpp test/realtime_start_test.cpp test/lockstep_gate_test.cpp test/driver_keys_test.cpp test/logic_runner_test.cpp test/node_input_test.cpp
  DEPS walk_runtime walk_fastdds_thread_id walk_realtime_start)
# The bare Fast DDS chain of the loop's shape: the transport's floor (scripts/loop_bench, docs/timing.md).
walk_add_executable(walk_loop_bench bench/loop_bench_main.cpp DEPS walk_runtime)
walk_add_man_page(walk_loop_bench "the bare Fast DDS chain of the control loop's shape, timed")
walk_export_package(DEPENDENCIES walk_interfaces walk_config Threads CLI11)

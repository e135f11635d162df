cmake_minimum_required(VERSION 3.16)
project(walk_system_tests NONE)
find_package(walk_cmake REQUIRED)
include(CTest)
# Each system test runs real processes from the installed workspace (install/bin on PATH, as after
# `source install/setup.bash`) in its own DDS domain, so tests never hear each other.
# Arguments after the domain go to the script.
function(walk_system_test name script domain)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/system/${script} ${ARGN}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/..)
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "WALK_DOMAIN_ID=${domain}" TIMEOUT 300)
endfunction()
# walk_system_tests(NAME DOMAIN [NAME DOMAIN...]): the test NAME runs system/NAME_test.sh in domain DOMAIN.
function(walk_system_tests)
  while(ARGN)
    list(POP_FRONT ARGN name domain)
    walk_system_test(${name} ${name}_test.sh ${domain})
  endwhile()
endfunction()
walk_system_tests(
  runtime_system 11  command_line 12  node_config_error 13  topic_docs 14  walkctl_topic 64
  sim_standing 21  sim_bump_wedge 22  sim_determinism 23  sim_reject 24  record_system 31
  walk_open_loop 41  walk_layer_drop 42  walk_determinism 43  layer_container 62  walk_compliance 44
  courses_campaign 45  doc_examples 47  record_bench 32  loop_bench 65  foxglove_recording 48
  sensor_faults 49  chaos 56  limits 57)
walk_system_test(planner_loss safe_stop_test.sh 58 planner)
walk_system_test(commander_loss safe_stop_test.sh 59 commander)
walk_system_tests(secure 66  two_hosts 67  replay 68  heading_keeper 69  step_adjuster 52
  deflection_compensation 54  bump_experiment 61)
# Tests that skip (exit 77) where what they need is missing.
set_tests_properties(record_system record_bench foxglove_recording replay PROPERTIES SKIP_RETURN_CODE 77)
set_tests_properties(bump_experiment PROPERTIES TIMEOUT 900)
set_tests_properties(secure PROPERTIES TIMEOUT 600)  # up to three starts of each walk (secure_test.sh)
# clang-tidy over every translation unit (.clang-tidy; about 13 minutes on 2 cores): a finding fails it.
add_test(NAME lint COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/../scripts/lint WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/..)
set_tests_properties(lint PROPERTIES TIMEOUT 2400)
# The libFuzzer targets of tests/fuzz, a fixed seeded number of runs each (scripts/fuzz runs them longer); skips
# without clang's fuzzer runtime.
add_test(NAME fuzz_smoke COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/../scripts/fuzz --smoke
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/..)
set_tests_properties(fuzz_smoke PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
# The layout of every C++ file (.clang-format); `scripts/format` fixes what this reports.
add_test(NAME format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/../scripts/format --check
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/..)

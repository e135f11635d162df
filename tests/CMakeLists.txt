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
walk_system_test(runtime_system runtime_system_test.sh 11)
walk_system_test(command_line command_line_test.sh 12)
walk_system_test(node_config_error node_config_error_test.sh 13)
walk_system_test(topic_docs topic_docs_test.sh 14)
walk_system_test(walkctl_topic walkctl_topic_test.sh 64)
walk_system_test(sim_standing sim_standing_test.sh 21)
walk_system_test(sim_bump_wedge sim_bump_wedge_test.sh 22)
walk_system_test(sim_determinism sim_determinism_test.sh 23)
walk_system_test(sim_reject sim_reject_test.sh 24)
walk_system_test(record_system record_system_test.sh 31)
set_tests_properties(record_system PROPERTIES SKIP_RETURN_CODE 77)
walk_system_test(walk_open_loop walk_open_loop_test.sh 41)
walk_system_test(walk_layer_drop walk_layer_drop_test.sh 42)
walk_system_test(walk_determinism walk_determinism_test.sh 43)
walk_system_test(walk_compliance walk_compliance_test.sh 44)
walk_system_test(courses_campaign courses_campaign_test.sh 45)
walk_system_test(doc_examples doc_examples_test.sh 47)
walk_system_test(record_bench record_bench_test.sh 32)
walk_system_test(loop_bench loop_bench_test.sh 65)
set_tests_properties(record_bench PROPERTIES SKIP_RETURN_CODE 77)
walk_system_test(foxglove_recording foxglove_recording_test.sh 48)
walk_system_test(sensor_faults sensor_faults_test.sh 49)
walk_system_test(chaos chaos_test.sh 56)
walk_system_test(limits limits_test.sh 57)
walk_system_test(planner_loss safe_stop_test.sh 58 planner)
walk_system_test(commander_loss safe_stop_test.sh 59 commander)
walk_system_test(secure secure_test.sh 66)
walk_system_test(two_hosts two_hosts_test.sh 67)
walk_system_test(replay replay_test.sh 68)
set_tests_properties(replay PROPERTIES SKIP_RETURN_CODE 77)
# clang-tidy over every translation unit (.clang-tidy; about 13 minutes on 2 cores): a finding fails it.
add_test(NAME lint COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/../scripts/lint WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/..)
set_tests_properties(lint PROPERTIES TIMEOUT 2400)
set_tests_properties(foxglove_recording PROPERTIES SKIP_RETURN_CODE 77)
# The libFuzzer targets of tests/fuzz, a fixed seeded number of runs each (scripts/fuzz runs them longer); skips
# without clang's fuzzer runtime.
add_test(NAME fuzz_smoke COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/../scripts/fuzz --smoke
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/..)
set_tests_properties(fuzz_smoke PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
# The layout of every C++ file (.clang-format); `scripts/format` fixes what this reports.
add_test(NAME format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/../scripts/format --check
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/..)

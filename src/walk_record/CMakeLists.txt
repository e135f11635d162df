cmake_minimum_required(VERSION 3.16)
project(walk_record LANGUAGES CXX)

find_package(walk_cmake REQUIRED)
walk_package_setup()

find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)

# --- walk_mcap: the MCAP file format (mcap.dev/spec), no DDS -------------------------------------
walk_add_library(walk_mcap
  src/crc32.cpp
  src/byte_reader.cpp
  src/byte_writer.cpp
  src/record_codec.cpp
  src/compression.cpp
  src/chunk_builder.cpp
  src/mcap_assembler.cpp
  src/mcap_writer.cpp
  src/file_source.cpp
  src/chunk_decoder.cpp
  src/mcap_reader.cpp
  src/mcap_verify.cpp
  src/message_cursor.cpp
  src/recover.cpp)
# Compression libraries stay private: downstream code sees only walk_mcap's own headers.
target_link_libraries(walk_mcap PRIVATE PkgConfig::ZSTD PkgConfig::LZ4)

# --- tests ---------------------------------------------------------------------------------------
walk_add_gtest(walk_mcap_test
  test/crc32_test.cpp
  test/round_trip_test.cpp
  test/crc_mismatch_test.cpp
  test/recover_test.cpp
  test/test_files.cpp
  DEPS walk_mcap)
# Own binary: it replaces the global operator new to count allocations.
walk_add_gtest(walk_mcap_allocation_test test/allocation_test.cpp test/test_files.cpp DEPS walk_mcap)

if(BUILD_TESTING)
  # Writes a small OMG IDL / XCDR1 file and its expected decoded values, then the official
  # TypeScript reader (tests/mcap_conformance) checks both.
  add_executable(conformance_writer test/conformance_writer.cpp)
  target_link_libraries(conformance_writer PRIVATE walk_mcap)
  set(WALK_MCAP_CONFORMANCE_DIR "${WALK_SOURCE_ROOT}/tests/mcap_conformance")
  foreach(compression zstd lz4 none)
    add_test(NAME mcap_conformance_${compression}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/run_conformance.sh
        $<TARGET_FILE:conformance_writer> ${compression}
        ${CMAKE_CURRENT_BINARY_DIR}/conformance_${compression} ${WALK_MCAP_CONFORMANCE_DIR})
    set_tests_properties(mcap_conformance_${compression} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
endif()

# --- DDS recorder, player and exporter ---------------------------------------------------------------
find_package(walk_runtime REQUIRED)
find_package(walk_fields REQUIRED)
walk_add_library(walk_record_node
  src/node/raw_type.cpp
  src/node/topic_selection.cpp
  src/node/record_queue.cpp
  src/node/raw_topic_reader.cpp
  src/node/recorder.cpp
  src/node/recording_files.cpp
  src/node/raw_topic_writer.cpp
  src/node/player.cpp
  src/node/csv_export.cpp
  src/node/replay_backend.cpp
  DEPS walk_mcap walk_runtime::walk_runtime walk_fields::walk_fields)
walk_add_executable(walk_record src/node/recorder_main.cpp DEPS walk_record_node)
walk_add_executable(walk_play src/node/play_main.cpp DEPS walk_record_node)
walk_add_executable(walk_export src/node/export_main.cpp DEPS walk_record_node)
walk_add_executable(walk_replay src/node/replay_main.cpp DEPS walk_record_node)

walk_add_gtest(walk_record_node_test
  test/node/raw_type_test.cpp
  test/node/topic_selection_test.cpp
  test/node/record_queue_test.cpp
  test/node/recording_files_test.cpp
  test/node/csv_export_test.cpp
  test/node/replay_backend_test.cpp
  test/node/node_test_support.cpp
  DEPS walk_record_node)
# Real DDS in one process (domains 36 and 37): its own binary, so that a DDS hiccup is told apart.
# With the stack's Fast DDS thread-id replacement (walk_runtime), so that Fast DDS's own assertions check it.
walk_add_gtest(walk_record_dds_test test/node/recorder_dds_test.cpp test/node/node_test_support.cpp
  DEPS walk_record_node walk_runtime::fastdds_thread_id)

# --- benchmarks ----------------------------------------------------------------------------------
walk_add_benchmark(mcap_bench bench/mcap_bench.cpp DEPS walk_mcap)
# Recorder through DDS: a real walk_record process under 1 kHz load (see bench/record_bench_main.cpp).
walk_add_executable(walk_record_bench bench/record_bench_main.cpp DEPS walk_record_node)

walk_add_man_page(walk_record "the DDS topic recorder (MCAP)")
walk_add_man_page(walk_play "re-publishes an MCAP recording on its DDS topics")
walk_add_man_page(walk_export "writes one CSV per topic of an MCAP recording")
walk_add_man_page(walk_replay "a sensor driver that replays a recording, for the controllers to run again on it")
walk_export_package(DEPENDENCIES walk_runtime walk_fields)

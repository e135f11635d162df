# libFuzzer targets for the parsers that read what a user or another process hands us: config YAML,
# launch files, MCAP recordings and CDR samples. Its own project, built by clang++ (the workspace
# stays g++): it compiles the sources under test directly with ASan + UBSan + fuzzer coverage, and
# regenerates the IDL type support with fastddsgen here (generated code is never committed).
# Built and run by scripts/fuzz; see docs/decisions.md, "Fuzzing".
cmake_minimum_required(VERSION 3.16)
project(walk_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "walk_fuzz needs clang++ (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
find_package(PkgConfig REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_program(FASTDDSGEN fastddsgen REQUIRED)
include(${ROOT}/interfaces/cmake/fastddsgen.cmake)

# Instrumented code under test; the fuzzer's main is linked into each target only.
set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(${SANITIZE} -fsanitize=fuzzer-no-link)
add_link_options(${SANITIZE})

set(GEN ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(GEN_SOURCES)
foreach(name walk_msgs foxglove_msgs)
  walk_fastddsgen(${name} ${ROOT}/interfaces/idl/${name}.idl ${GEN})
endforeach()
set_source_files_properties(${GEN_SOURCES} PROPERTIES COMPILE_OPTIONS "-w")

add_library(fuzz_config STATIC ${ROOT}/src/walk_config/src/config_reader.cpp ${ROOT}/src/walk_config/src/overrides.cpp)
target_include_directories(fuzz_config PUBLIC ${ROOT}/src/walk_config/include)
target_link_libraries(fuzz_config PUBLIC yaml-cpp)

add_library(fuzz_launch STATIC ${ROOT}/src/walk_tools/src/launch_file.cpp)
target_include_directories(fuzz_launch PUBLIC ${ROOT}/src/walk_tools/include)
target_link_libraries(fuzz_launch PUBLIC fuzz_config)

file(GLOB MCAP_SOURCES ${ROOT}/src/walk_record/src/*.cpp)
add_library(fuzz_mcap STATIC ${MCAP_SOURCES})
target_include_directories(fuzz_mcap PUBLIC ${ROOT}/src/walk_record/include)
target_link_libraries(fuzz_mcap PRIVATE PkgConfig::ZSTD PkgConfig::LZ4)

add_library(fuzz_types STATIC ${GEN_SOURCES} ${ROOT}/interfaces/src/topics.cpp
  ${ROOT}/src/walk_fields/src/field_walker.cpp ${ROOT}/src/walk_fields/src/field_selection.cpp
  ${ROOT}/src/walk_record/src/node/raw_type.cpp ${ROOT}/src/walk_record/src/node/csv_export.cpp)
target_include_directories(fuzz_types PUBLIC ${GEN} ${ROOT}/interfaces/include ${ROOT}/src/walk_fields/include
  ${ROOT}/src/walk_record/include)
target_link_libraries(fuzz_types PUBLIC fuzz_mcap fastrtps fastcdr)

function(walk_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()
walk_fuzz_target(fuzz_config_reader fuzz_config)
walk_fuzz_target(fuzz_launch_file fuzz_launch)
walk_fuzz_target(fuzz_mcap_reader fuzz_types)
walk_fuzz_target(fuzz_cdr_topics fuzz_types)

# Writes the MCAP and CDR seeds of the corpus (run by hand, see scripts/fuzz --seeds).
add_executable(make_seeds make_seeds.cpp)
target_link_libraries(make_seeds PRIVATE fuzz_types)

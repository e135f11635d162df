cmake_minimum_required(VERSION 3.16)
project(walk_interfaces CXX)
find_package(walk_cmake REQUIRED)
walk_package_setup()
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)
include(cmake/fastddsgen.cmake)

# fastddsgen output is generated here at build time and never committed.
set(GEN ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(IDL_NAMES walk_msgs foxglove_msgs)
set(GEN_SOURCES)
set(GEN_HEADERS)
set(IDL_TEXT_SOURCES)
foreach(name IN LISTS IDL_NAMES)
  set(idl ${CMAKE_CURRENT_SOURCE_DIR}/idl/${name}.idl)
  walk_fastddsgen(${name} ${idl} ${GEN})
  # The IDL text, embedded so that the recorder can write it as each type's MCAP schema.
  set(text_cpp ${CMAKE_CURRENT_BINARY_DIR}/${name}_idl_text.cpp)
  add_custom_command(
    OUTPUT ${text_cpp}
    COMMAND ${CMAKE_COMMAND} -DIDL=${idl} -DOUT=${text_cpp} -DFUNCTION=${name}_idl_text
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_idl.cmake
    DEPENDS ${idl} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_idl.cmake)
  list(APPEND IDL_TEXT_SOURCES ${text_cpp})
  install(FILES ${idl} DESTINATION share/walk_interfaces/idl)
endforeach()

walk_add_library(walk_interfaces ${GEN_SOURCES} ${IDL_TEXT_SOURCES} src/topics.cpp src/idl_text.cpp
  DEPS fastrtps fastcdr)
target_include_directories(walk_interfaces PUBLIC
  $<BUILD_INTERFACE:${GEN}> $<INSTALL_INTERFACE:include/walk_interfaces/generated>)
# Generated code is not ours: no warnings policing for it.
set_source_files_properties(${GEN_SOURCES} PROPERTIES COMPILE_OPTIONS "-w")
install(FILES ${GEN_HEADERS} DESTINATION include/walk_interfaces/generated)

walk_add_gtest(walk_interfaces_test test/interfaces_test.cpp DEPS walk_interfaces)
walk_export_package(DEPENDENCIES fastcdr fastrtps)

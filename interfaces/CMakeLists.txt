cmake_minimum_required(VERSION 3.16)
project(walk_interfaces CXX)
find_package(walk_cmake REQUIRED)
walk_package_setup()
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

# fastddsgen output is generated here at build time and never committed.
set(IDL ${CMAKE_CURRENT_SOURCE_DIR}/idl/walk_msgs.idl)
set(GEN ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(GEN_SOURCES ${GEN}/walk_msgs.cxx ${GEN}/walk_msgsPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${GEN_SOURCES} ${GEN}/walk_msgs.h ${GEN}/walk_msgsPubSubTypes.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${GEN}
  COMMAND ${FASTDDSGEN} -replace -d ${GEN} ${IDL}
  DEPENDS ${IDL}
  COMMENT "fastddsgen walk_msgs.idl")

# The IDL text, embedded so that the recorder can write it as each type's MCAP schema.
set(IDL_TEXT_CPP ${CMAKE_CURRENT_BINARY_DIR}/idl_text.cpp)
add_custom_command(
  OUTPUT ${IDL_TEXT_CPP}
  COMMAND ${CMAKE_COMMAND} -DIDL=${IDL} -DOUT=${IDL_TEXT_CPP} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_idl.cmake
  DEPENDS ${IDL} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_idl.cmake)

walk_add_library(walk_interfaces ${GEN_SOURCES} ${IDL_TEXT_CPP} src/topics.cpp
  DEPS fastrtps fastcdr)
target_include_directories(walk_interfaces PUBLIC
  $<BUILD_INTERFACE:${GEN}> $<INSTALL_INTERFACE:include/walk_interfaces/generated>)
# Generated code is not ours: no warnings policing for it.
set_source_files_properties(${GEN_SOURCES} PROPERTIES COMPILE_OPTIONS "-w")
install(FILES ${GEN}/walk_msgs.h ${GEN}/walk_msgsPubSubTypes.h DESTINATION include/walk_interfaces/generated)
install(FILES ${IDL} DESTINATION share/walk_interfaces/idl)

walk_add_gtest(walk_interfaces_test test/interfaces_test.cpp DEPS walk_interfaces)
walk_export_package(DEPENDENCIES fastcdr fastrtps)

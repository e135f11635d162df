# Shared shape of every package of the walking stack, so that each CMakeLists.txt says only what is
# particular to it. Usage:
#   find_package(walk_cmake REQUIRED)
#   walk_package_setup()                      # C++17, warnings, rpath, testing
#   walk_add_library(NAME src/a.cpp ... DEPS Eigen3::Eigen other::target)
#   walk_add_executable(NAME src/main.cpp DEPS NAME)
#   walk_add_gtest(NAME test/a_test.cpp DEPS NAME)
#   walk_add_benchmark(NAME bench/a_bench.cpp DEPS NAME)
#   walk_add_man_page(NAME "what it is")      # NAME.1 from its --help (help2man), share/man/man1
#   walk_export_package(DEPENDENCIES Eigen3 urdfdom)   # writes <project>-config.cmake

macro(walk_package_setup)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")
  set(CMAKE_INSTALL_RPATH_USE_LINK_PATH TRUE)
  include(GNUInstallDirs)
  set(CMAKE_INSTALL_LIBDIR lib)
  # The repository root (the folder holding colcon.meta), for tests that read config/ files.
  get_filename_component(WALK_SOURCE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}" ABSOLUTE)
  while(NOT EXISTS "${WALK_SOURCE_ROOT}/colcon.meta" AND NOT WALK_SOURCE_ROOT STREQUAL "/")
    get_filename_component(WALK_SOURCE_ROOT "${WALK_SOURCE_ROOT}" DIRECTORY)
  endwhile()
  include(CTest)
  if(BUILD_TESTING)
    find_package(GTest REQUIRED)
    include(GoogleTest)
  endif()
endmacro()

# Warnings fail the build (WALK_WERROR=OFF to build anyway, e.g. with another compiler's new warnings).
option(WALK_WERROR "treat compiler warnings as errors" ON)
function(_walk_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(WALK_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

function(walk_add_library name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_library(${name} SHARED ${ARG_UNPARSED_ARGUMENTS})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  _walk_warnings(${name})
  install(TARGETS ${name} EXPORT ${PROJECT_NAME}-targets
    LIBRARY DESTINATION lib ARCHIVE DESTINATION lib RUNTIME DESTINATION bin)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/include)
    install(DIRECTORY include/ DESTINATION include)
  endif()
endfunction()

function(walk_add_executable name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  # Every process answers Fast DDS's per-sample thread-id assertion from a cache (walk_runtime's
  # src/fastdds_thread_id.cpp); in executables only, where interposition is sure to come first.
  if(TARGET walk_runtime::fastdds_thread_id)
    target_link_libraries(${name} PRIVATE walk_runtime::fastdds_thread_id)
  elseif(TARGET walk_fastdds_thread_id)
    target_link_libraries(${name} PRIVATE walk_fastdds_thread_id)
  endif()
  # Real-time scheduling and memory locking when the environment asks (walk_runtime's src/realtime_start.cpp).
  if(TARGET walk_runtime::realtime_start)
    target_link_libraries(${name} PRIVATE walk_runtime::realtime_start)
  elseif(TARGET walk_realtime_start)
    target_link_libraries(${name} PRIVATE walk_realtime_start)
  endif()
  _walk_warnings(${name})
  install(TARGETS ${name} RUNTIME DESTINATION bin)
endfunction()

# A man page generated at build time from the executable's --help and --version (help2man), installed
# to share/man/man1 (`MANPATH=install/share/man: man walkctl`).
function(walk_add_man_page target description)
  find_program(WALK_HELP2MAN help2man)
  if(NOT WALK_HELP2MAN)
    message(STATUS "help2man not found: no man page for ${target}")
    return()
  endif()
  get_target_property(program ${target} OUTPUT_NAME)
  if(NOT program)
    set(program ${target})
  endif()
  set(page ${CMAKE_CURRENT_BINARY_DIR}/${program}.1)
  add_custom_command(OUTPUT ${page}
    COMMAND ${WALK_HELP2MAN} --no-info --no-discard-stderr --section=1 --name=${description}
            --output=${page} $<TARGET_FILE:${target}>
    DEPENDS ${target} COMMENT "man page ${program}.1" VERBATIM)
  add_custom_target(${target}_man ALL DEPENDS ${page})
  install(FILES ${page} DESTINATION share/man/man1)
endfunction()

function(walk_add_gtest name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  if(NOT BUILD_TESTING)
    return()
  endif()
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE WALK_SOURCE_ROOT="${WALK_SOURCE_ROOT}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

function(walk_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  find_package(benchmark QUIET)
  if(NOT benchmark_FOUND)
    message(STATUS "Google Benchmark not found: ${name} is not built")
    return()
  endif()
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark benchmark::benchmark_main)
  install(TARGETS ${name} RUNTIME DESTINATION bin)
endfunction()

# Writes <project>-config.cmake so that downstream packages can find_package(<project>).
function(walk_export_package)
  cmake_parse_arguments(ARG "" "" "DEPENDENCIES" ${ARGN})
  set(cfg "${CMAKE_CURRENT_BINARY_DIR}/${PROJECT_NAME}-config.cmake")
  set(text "include(CMakeFindDependencyMacro)\n")
  foreach(dep ${ARG_DEPENDENCIES})
    string(APPEND text "find_dependency(${dep})\n")
  endforeach()
  string(APPEND text "include(\"\${CMAKE_CURRENT_LIST_DIR}/${PROJECT_NAME}-targets.cmake\")\n")
  file(WRITE ${cfg} "${text}")
  install(FILES ${cfg} DESTINATION share/${PROJECT_NAME}/cmake)
  install(EXPORT ${PROJECT_NAME}-targets NAMESPACE ${PROJECT_NAME}:: DESTINATION share/${PROJECT_NAME}/cmake)
endfunction()

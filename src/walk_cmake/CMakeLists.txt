cmake_minimum_required(VERSION 3.16)
project(walk_cmake NONE)
include(CMakePackageConfigHelpers)
install(FILES cmake/walk_cmake-config.cmake cmake/WalkPackage.cmake DESTINATION share/walk_cmake/cmake)

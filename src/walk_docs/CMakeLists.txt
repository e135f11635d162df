cmake_minimum_required(VERSION 3.16)
project(walk_docs CXX)
find_package(walk_cmake REQUIRED)
walk_package_setup()
# The reference docs generated from the code: docs/parameters.md from every process's ParamTable rows. This is
# the one package that sees every table, so no process package depends on another for its docs.
find_package(walk_control REQUIRED)
find_package(walk_commander REQUIRED)
find_package(walk_planner REQUIRED)
find_package(walk_sim REQUIRED)
find_package(walk_runtime REQUIRED)
find_package(walk_record REQUIRED)
find_package(walk_viz REQUIRED)
walk_add_library(walk_docs src/parameters_doc.cpp
  DEPS walk_control::walk_control walk_commander::walk_commander walk_planner::walk_planner walk_sim::walk_sim
  walk_runtime::walk_runtime walk_record::walk_record_node walk_viz::walk_viz)
walk_add_executable(walk_param_doc tools/param_doc_main.cpp DEPS walk_docs)
walk_add_gtest(walk_param_doc_test test/param_doc_test.cpp DEPS walk_docs)
walk_add_man_page(walk_param_doc "prints the processes' parameter tables as Markdown")
walk_export_package(DEPENDENCIES walk_control walk_commander walk_planner walk_sim walk_runtime walk_record walk_viz)

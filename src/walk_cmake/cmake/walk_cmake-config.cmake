include("${CMAKE_CURRENT_LIST_DIR}/WalkPackage.cmake")

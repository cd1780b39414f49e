# Fixture helpers shared by every test executable (paths to fixtures, the shared head scan).
add_library(planner_test_support STATIC test_paths.cpp)
target_include_directories(planner_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(planner_test_support PUBLIC planner_common)
target_compile_definitions(planner_test_support PRIVATE
  PLANNER_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PLANNER_BINARY_DIR="${PROJECT_BINARY_DIR}")

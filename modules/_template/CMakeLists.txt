# The tmpl-module module (made by scripts/new-module.sh from modules/_template/). Builds in the
# planner's tree (add_subdirectory from modules/CMakeLists.txt) or alone against the installed
# SDK: cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/sdk.
cmake_minimum_required(VERSION 3.20)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  # Out of tree: the SDK gives Planner::common and planner_add_module(); the tree sets the rest.
  project(TmplModule LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  find_package(PlannerSDK 0.1 REQUIRED)
  set(PLANNER_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  option(PLANNER_BUILD_TESTS "Build the GoogleTest tests of the logic" ON)
  if(PLANNER_BUILD_TESTS)
    find_package(GTest REQUIRED)
    include(GoogleTest)
    enable_testing()
  endif()
endif()

# The science: Qt-free, ABI-free, tested directly.
add_library(tmpl_module_logic STATIC logic/tmpl_module_logic.cpp logic/tmpl_module_parameters.cpp)
target_include_directories(tmpl_module_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/logic)
target_link_libraries(tmpl_module_logic PUBLIC Planner::common)
target_compile_options(tmpl_module_logic PRIVATE ${PLANNER_WARNINGS})

# The library the host loads (its C entry) and the panel copied beside it.
planner_add_module(tmpl-module SOURCES tmpl_module_entry.cpp LIBRARIES tmpl_module_logic
  WEB_DIR ${CMAKE_CURRENT_SOURCE_DIR}/web)

if(PLANNER_BUILD_TESTS)
  add_executable(tmpl_module_tests tests/tmpl_module_logic_test.cpp)
  target_link_libraries(tmpl_module_tests PRIVATE tmpl_module_logic GTest::gtest_main)
  target_compile_options(tmpl_module_tests PRIVATE ${PLANNER_WARNINGS})
  gtest_discover_tests(tmpl_module_tests DISCOVERY_TIMEOUT 60)
endif()

# fat_grafting_tests: the logic driven directly (fake host), and the real module library
# driven through the host core (when it is built).
file(GLOB FAT_GRAFTING_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(_fg_host_core "")
foreach(_candidate planner_host_core planner_host Planner::host_core)
  if(TARGET ${_candidate} AND NOT _fg_host_core)
    set(_fg_host_core ${_candidate})
  endif()
endforeach()
if(NOT _fg_host_core)
  list(FILTER FAT_GRAFTING_TEST_SOURCES EXCLUDE REGEX ".*module_library_test\\.cpp$")
endif()
add_executable(fat_grafting_tests ${FAT_GRAFTING_TEST_SOURCES})
target_link_libraries(fat_grafting_tests PRIVATE fat_grafting_logic planner_io planner_test_support
                      GTest::gtest GTest::gtest_main ${_fg_host_core})
target_compile_options(fat_grafting_tests PRIVATE ${PLANNER_WARNINGS})
target_compile_definitions(fat_grafting_tests PRIVATE
  PLANNER_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PLANNER_BINARY_DIR="${PROJECT_BINARY_DIR}"
  FAT_GRAFTING_MODULE_PATH="$<TARGET_FILE:module_fat_grafting>")
add_dependencies(fat_grafting_tests module_fat_grafting)
gtest_discover_tests(fat_grafting_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

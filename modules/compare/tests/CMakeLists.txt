# compare_tests: the job on synthetic truth, the logic driven directly (fake host), the CLI plan
# and the export. The headless run and the independent check in Python run planner-cli.
file(GLOB COMPARE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(compare_tests ${COMPARE_TEST_SOURCES})
target_include_directories(compare_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/common/geometry)
find_package(ZLIB REQUIRED)  # map_image_test decodes the PNG
target_link_libraries(compare_tests PRIVATE compare_logic planner_test_support ZLIB::ZLIB GTest::gtest GTest::gtest_main)
target_compile_options(compare_tests PRIVATE ${PLANNER_WARNINGS})
target_compile_definitions(compare_tests PRIVATE
  PLANNER_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PLANNER_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(compare_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The whole pipeline headless, and its numbers checked by an independent implementation (trimesh).
if(TARGET planner-cli)
  find_package(Python3 COMPONENTS Interpreter)
  set(_compare_py 1)
  if(Python3_Interpreter_FOUND)
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, trimesh, rtree"
                    RESULT_VARIABLE _compare_py OUTPUT_QUIET ERROR_QUIET)
  endif()
  if(NOT _compare_py EQUAL 0)
    planner_test_unavailable(compare_cli_independent_check "python3 lacks numpy/trimesh/rtree (scripts/install-deps.sh)")
  else()
    add_test(NAME compare_cli_independent_check
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/independent_check.py
                     --cli $<TARGET_FILE:planner-cli> --source ${PROJECT_SOURCE_DIR}
                     --work ${CMAKE_CURRENT_BINARY_DIR}/independent-check)
    # 28 s wall (18 s CPU) on the 2-core machine at load 7, shared by five sessions (9 planner-cli
    # runs of ~1 s CPU each, trimesh)
    set_tests_properties(compare_cli_independent_check PROPERTIES TIMEOUT 300 COST 28)
  endif()
endif()

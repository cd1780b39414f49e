# The Python binding's tests (pytest; scripts/install-deps.sh installs it): the phantom run
# against planner-cli's report.json, refusals and their messages, compare, array checks. A few
# seconds: two phantom runs of the binding and two of planner-cli.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE _python_test_tools
                OUTPUT_QUIET ERROR_QUIET)
if(NOT _python_test_tools EQUAL 0)
  if(PLANNER_REQUIRE_ALL_TESTS)
    message(FATAL_ERROR "The Python binding's tests need pytest and numpy for ${Python3_EXECUTABLE} "
                        "(scripts/install-deps.sh installs them)")
  endif()
  message(STATUS "Python binding tests: skipped (no pytest or numpy for ${Python3_EXECUTABLE})")
  return()
endif()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/out)
add_test(NAME Python.Binding
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(Python.Binding PROPERTIES TIMEOUT 300 ENVIRONMENT
  "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;PLANNER_CLI=$<TARGET_FILE:planner-cli>;PLANNER_SOURCE_DIR=${PROJECT_SOURCE_DIR};PLANNER_TEST_OUT=${CMAKE_CURRENT_BINARY_DIR}/out")

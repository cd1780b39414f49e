# The broad sets' cheap subset (tests/broad/broad_sets.py --quick): real planner-cli runs measured
# by Python (numpy, scipy, trimesh: scripts/install-deps.sh). Registered only where those import.
#   broad_sets_quick          --check base: must pass on main today (no crash, hang, refusal without
#                             a message, or closed-head volume > 0.1 % off).
#   broad_sets_quick_issue10  --check issue10: issue 10's "done when" (no leak, open heads within
#                             0.1 %, min angle >= 20°/10°, boundary on the smooth outline). FAILS on
#                             main today by design; DISABLED until the fixes land: the lead removes
#                             the DISABLED property when they do.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "broad sets: no python3, broad_sets_quick not registered")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, scipy, trimesh, rtree, matplotlib"
                RESULT_VARIABLE _broad_py OUTPUT_QUIET ERROR_QUIET)
if(NOT _broad_py EQUAL 0)
  message(STATUS "broad sets: python3 lacks numpy/scipy/trimesh/rtree/matplotlib (scripts/install-deps.sh), "
                 "broad_sets_quick not registered")
  return()
endif()
foreach(level base issue10)
  set(_name broad_sets_quick)
  if(NOT level STREQUAL "base")
    set(_name broad_sets_quick_${level})
  endif()
  add_test(NAME ${_name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/broad_sets.py --quick --check ${level}
                   --cli $<TARGET_FILE:planner-cli> --work ${CMAKE_BINARY_DIR}/broad-quick-${level} --jobs 1)
  # eight cases, up to ~30 s each on a busy machine (one runs into the solver's time budget)
  set_tests_properties(${_name} PROPERTIES TIMEOUT 900 LABELS broad)
endforeach()
set_tests_properties(broad_sets_quick_issue10 PROPERTIES DISABLED TRUE)

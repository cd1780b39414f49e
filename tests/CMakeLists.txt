# One GoogleTest executable per tier and area; each globs its folder.
# The long script tests carry a COST (their seconds): ctest -j starts the costliest first, and a
# fresh CI clone has no timings of its own yet, so without it they would start last and run alone.
function(planner_add_test_dir name dir)
  file(GLOB _srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT _srcs)
    return()
  endif()
  add_executable(${name} ${_srcs})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${ARGN})
  target_compile_options(${name} PRIVATE ${PLANNER_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    PLANNER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PLANNER_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(support)
planner_add_test_dir(common_core_tests ${CMAKE_CURRENT_SOURCE_DIR}/common/core planner_common planner_test_support)
planner_add_test_dir(common_geometry_tests ${CMAKE_CURRENT_SOURCE_DIR}/common/geometry planner_common planner_test_support)
planner_add_test_dir(common_physics_tests ${CMAKE_CURRENT_SOURCE_DIR}/common/physics planner_common planner_test_support)
planner_add_test_dir(wrappers_io_tests ${CMAKE_CURRENT_SOURCE_DIR}/wrappers planner_io planner_test_support)
add_subdirectory(host)
add_subdirectory(install)
add_subdirectory(broad)
# The accuracy oracle's own check (Python: numpy, scipy; scripts/install-deps.sh installs them): a
# flat layer with a circular pocket at two refinements, the volume held and the max height converged.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME fem_oracle_quick
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/fem_oracle/run_oracle.py --quick)
  set_tests_properties(fem_oracle_quick PROPERTIES TIMEOUT 600 COST 30)  # ~20 s with CHOLMOD, ~4 min with SuperLU only
else()
  planner_test_unavailable(fem_oracle_quick "no python3 (scripts/install-deps.sh)")
endif()
# Every format planner-cli writes, read by trimesh or parsed from its specification (Python:
# numpy, trimesh), and a model in RAS against LPS markups (issue 15). ~9 s: six phantom runs.
if(Python3_Interpreter_FOUND)
  add_test(NAME Formats.OutputsAreReadElsewhere
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/wrappers/outputs_read_elsewhere.py
                   $<TARGET_FILE:planner-cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/formats-read-elsewhere)
  set_tests_properties(Formats.OutputsAreReadElsewhere PROPERTIES TIMEOUT 120 COST 10)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/formats-read-elsewhere)
else()
  planner_test_unavailable(Formats.OutputsAreReadElsewhere "no python3 (scripts/install-deps.sh)")
endif()
# The input's vertex colours and texture carried to result.ply/.vtp/.obj (a coloured PLY and a
# textured OBJ made from the phantom at run time), the region files' unit, compare --out-format
# (issue 15), and a textured VTP in RAS as 3D Slicer saves one. ~8 s of CPU (four phantom runs and one
# compare); 10 s wall on an idle machine, 57-75 s at load 14.
if(Python3_Interpreter_FOUND)
  add_test(NAME Formats.ColoursAndTexturesCarried
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/wrappers/attributes_carried.py
                   $<TARGET_FILE:planner-cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/formats-attributes)
  set_tests_properties(Formats.ColoursAndTexturesCarried PROPERTIES TIMEOUT 240 COST 8)
else()
  planner_test_unavailable(Formats.ColoursAndTexturesCarried "no python3 (scripts/install-deps.sh)")
endif()
if(PLANNER_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
# 3D Slicer's part played by a script: planner-cli's --xml read as Slicer reads it, fat grafting
# and compare launched with the command line Slicer builds, <filter-progress> and the return
# parameters read back (issue 15, the Slicer CLI module). ~10 s.
if(Python3_Interpreter_FOUND)
  add_test(NAME Slicer.PlannerCliRunsAsASlicerCliModule
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/host/slicer/play_slicer.py
                   $<TARGET_FILE:planner-cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slicer-player)
  set_tests_properties(Slicer.PlannerCliRunsAsASlicerCliModule PROPERTIES TIMEOUT 120)
else()
  planner_test_unavailable(Slicer.PlannerCliRunsAsASlicerCliModule "no python3 (scripts/install-deps.sh)")
endif()
# docs/PARAMETERS.md says what the modules' parameter tables say (issues 15, 16: a parameter is
# written once). ~1 s.
if(TARGET planner-cli)
  add_test(NAME Docs.ParametersMatchTheTables
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:planner-cli> -DDOC=${PROJECT_SOURCE_DIR}/docs/PARAMETERS.md
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/host/parameter_docs.cmake)
  set_tests_properties(Docs.ParametersMatchTheTables PROPERTIES TIMEOUT 60)
endif()

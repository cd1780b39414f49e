# planner-bench: the run-time-versus-error harness. Prints tables, writes CSV and PNG plots.
find_package(VTK COMPONENTS ChartsCore ViewsContext2D RenderingContextOpenGL2 RenderingOpenGL2
  RenderingFreeType IOImage InteractionStyle QUIET)
file(GLOB _harness_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT VTK_FOUND)
  list(REMOVE_ITEM _harness_sources ${CMAKE_CURRENT_SOURCE_DIR}/plot.cpp)
  message(FATAL_ERROR "planner-bench draws its plots with VTK; install libvtk9-dev")
endif()
add_executable(planner-bench ${_harness_sources})
target_link_libraries(planner-bench PRIVATE planner_common planner_io planner_test_support)
target_compile_options(planner-bench PRIVATE ${PLANNER_WARNINGS})
target_compile_definitions(planner-bench PRIVATE PLANNER_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  PLANNER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(VTK_FOUND)
  target_link_libraries(planner-bench PRIVATE ${VTK_LIBRARIES})
  vtk_module_autoinit(TARGETS planner-bench MODULES ${VTK_LIBRARIES})
endif()

# The adapters between planner types and VTK: the only place besides host/app that includes VTK.
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel FiltersCore FiltersSources RenderingCore RenderingOpenGL2
  InteractionStyle RenderingAnnotation RenderingFreeType GUISupportQt IOImage)

file(GLOB PLANNER_VTK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(planner_vtk STATIC ${PLANNER_VTK_SOURCES})
add_library(Planner::vtk ALIAS planner_vtk)
target_include_directories(planner_vtk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(planner_vtk PUBLIC planner_common
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingAnnotation VTK::RenderingFreeType
  VTK::GUISupportQt VTK::IOImage)
target_compile_options(planner_vtk PRIVATE ${PLANNER_WARNINGS})
vtk_module_autoinit(TARGETS planner_vtk MODULES
  VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)

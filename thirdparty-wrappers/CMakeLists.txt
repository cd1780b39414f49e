# The only tier that includes assimp and VTK (mesh files) and the adapters to VTK and Qt types.
# Modules reach third-party code only through here and through common/.
find_package(assimp REQUIRED)
# VTK's own readers and writers for .vtk and .vtp (3D Slicer's model formats); only its IO and
# data model, so the headless build needs no rendering.
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore IOLegacy IOXML)
# zlib's deflate for PNG pictures (png_image.h): a map written headless, without X or VTK rendering.
find_package(ZLIB REQUIRED)

file(GLOB PLANNER_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cpp)
add_library(planner_io SHARED ${PLANNER_IO_SOURCES})
add_library(Planner::io ALIAS planner_io)
target_include_directories(planner_io PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(planner_io PUBLIC planner_common PRIVATE assimp::assimp ZLIB::ZLIB
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOLegacy VTK::IOXML)
target_compile_options(planner_io PRIVATE ${PLANNER_WARNINGS})
# planner::io::plannerVersion(): the version a report states (provenance.h).
target_compile_definitions(planner_io PRIVATE PLANNER_VERSION="${PROJECT_VERSION}")
set_target_properties(planner_io PROPERTIES OUTPUT_NAME planner-io EXPORT_NAME io VERSION ${PROJECT_VERSION} SOVERSION 1)
install(TARGETS planner_io EXPORT PlannerSDK LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  COMPONENT runtime NAMELINK_COMPONENT sdk)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT sdk)

install(EXPORT PlannerSDK NAMESPACE Planner:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/PlannerSDK COMPONENT sdk)

if(PLANNER_BUILD_GUI)
  add_subdirectory(vtk)
endif()

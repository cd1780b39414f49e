# The common-components tier: mesh types, geometry, physics, logging, threading, and the
# module SDK. Free of Qt and VTK so that module logic is testable alone.
# Sources are globbed per area so that adding a file (one idea each) needs no CMake edit.
file(GLOB_RECURSE PLANNER_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)

add_library(planner_common SHARED ${PLANNER_COMMON_SOURCES})
add_library(Planner::common ALIAS planner_common)
target_include_directories(planner_common PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(planner_common PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
target_compile_options(planner_common PRIVATE ${PLANNER_WARNINGS})
target_compile_definitions(planner_common PRIVATE PLANNER_COMMON_BUILDING)
set_target_properties(planner_common PROPERTIES OUTPUT_NAME planner-common EXPORT_NAME common
  VERSION ${PROJECT_VERSION} SOVERSION 1)

install(TARGETS planner_common EXPORT PlannerSDK LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT sdk)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT sdk)

# The SDK for modules built outside this tree: headers, libraries, a CMake package.
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/PlannerSDKConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/PlannerSDKConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/PlannerSDK)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/PlannerSDKConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/PlannerSDKConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/PlannerSDKConfigVersion.cmake
  cmake/PlannerModule.cmake cmake/module.map DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/PlannerSDK COMPONENT sdk)

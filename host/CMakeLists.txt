# The host tier: a plain C++ core (model store, module loader, script runner) shared by the
# headless runner planner-cli and the Qt/VTK desktop app planner.
file(GLOB PLANNER_HOST_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/src/*.cpp)
add_library(planner_host_core STATIC ${PLANNER_HOST_CORE_SOURCES})
target_include_directories(planner_host_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/core/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core/src)
target_link_libraries(planner_host_core PUBLIC planner_common planner_io ${CMAKE_DL_LIBS})
target_compile_options(planner_host_core PRIVATE ${PLANNER_WARNINGS})

add_executable(planner-module-probe core/probe_main.cpp)
target_include_directories(planner-module-probe PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core/src)
target_link_libraries(planner-module-probe PRIVATE planner_host_core)

add_subdirectory(cli)
if(PLANNER_BUILD_GUI)
  add_subdirectory(app)
endif()

install(TARGETS planner-module-probe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

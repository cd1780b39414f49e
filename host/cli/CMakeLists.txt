# planner-cli: the headless runner. Same loader and model store as the desktop app; no Qt, no X.
# The flag parser is a library of its own: pure, tested and fuzzed without the program.
add_library(planner_cli_args STATIC cli_args.cpp)
target_include_directories(planner_cli_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(planner_cli_args PRIVATE ${PLANNER_WARNINGS})

add_executable(planner-cli main.cpp cli_modules.cpp cli_run.cpp contained_run.cpp executable_dir.cpp module_help.cpp module_sem.cpp)
# `planner-cli --version`: the project's version from CMake.
target_compile_definitions(planner-cli PRIVATE PLANNER_VERSION="${PROJECT_VERSION}")
target_link_libraries(planner-cli PRIVATE planner_host_core planner_cli_args)
target_compile_options(planner-cli PRIVATE ${PLANNER_WARNINGS})
install(TARGETS planner-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

# 3D Slicer finds a CLI module as an executable answering `--xml`: one wrapper per module in
# bin/slicer-modules/ (add that folder to Slicer's additional module paths).
foreach(_slicer_module fat-grafting compare)
  file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/bin/slicer-modules/${_slicer_module}
       CONTENT "#!/bin/sh\n# 3D Slicer CLI module: planner-cli run ${_slicer_module}\nexec \"$(dirname \"$(readlink -f \"$0\")\")/../planner-cli\" run ${_slicer_module} \"$@\"\n"
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
endforeach()
install(DIRECTORY ${CMAKE_BINARY_DIR}/bin/slicer-modules/ DESTINATION ${CMAKE_INSTALL_BINDIR}/slicer-modules
  USE_SOURCE_PERMISSIONS COMPONENT runtime)

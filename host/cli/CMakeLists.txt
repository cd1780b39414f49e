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
install(TARGETS planner-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

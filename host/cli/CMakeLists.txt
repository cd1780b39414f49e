# planner-cli: the headless runner. Same loader and model store as the desktop app; no Qt, no X.
add_executable(planner-cli main.cpp cli_modules.cpp cli_run.cpp executable_dir.cpp)
target_link_libraries(planner-cli PRIVATE planner_host_core)
target_compile_options(planner-cli PRIVATE ${PLANNER_WARNINGS})
install(TARGETS planner-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

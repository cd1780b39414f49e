# The session file format: plain C++ (no Qt, no host core) so that tests link it alone.
add_library(planner_session STATIC session_file.cpp)
target_include_directories(planner_session PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(planner_session PUBLIC planner_common)
target_compile_options(planner_session PRIVATE ${PLANNER_WARNINGS})

# The compare module: C++ logic (no GUI), the module library, its panels and its tests.
file(GLOB COMPARE_LOGIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/logic/*.cpp)
add_library(compare_logic STATIC ${COMPARE_LOGIC_SOURCES})
target_include_directories(compare_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(compare_logic PUBLIC planner_common planner_io Threads::Threads)
target_compile_options(compare_logic PRIVATE ${PLANNER_WARNINGS})
set_target_properties(compare_logic PROPERTIES POSITION_INDEPENDENT_CODE ON)

planner_add_module(compare
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/module/compare_module.cpp
  LIBRARIES compare_logic
  WEB_DIR ${CMAKE_CURRENT_SOURCE_DIR}/web)

if(PLANNER_BUILD_TESTS)
  add_subdirectory(tests)
endif()

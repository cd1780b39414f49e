# The source system's example scenes (a particle box, a falling ball, cloths with balls),
# runnable headless from planner-cli and shown in the host as models.
add_library(physics_scenarios_logic STATIC logic/scenario_runner.cpp logic/scenario_models.cpp
  logic/scene_player.cpp logic/scene_view_events.cpp)
target_include_directories(physics_scenarios_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/logic)
target_link_libraries(physics_scenarios_logic PUBLIC planner_common)
target_compile_options(physics_scenarios_logic PRIVATE ${PLANNER_WARNINGS})

# The panel (web/): the scene, play / pause / step / reset, the speed, the rates; the view animates.
planner_add_module(physics-scenarios SOURCES physics_scenarios_module.cpp LIBRARIES physics_scenarios_logic
  WEB_DIR ${CMAKE_CURRENT_SOURCE_DIR}/web)

if(PLANNER_BUILD_TESTS)
  add_executable(physics_scenarios_tests tests/scenario_runner_test.cpp tests/scene_player_test.cpp)
  target_link_libraries(physics_scenarios_tests PRIVATE physics_scenarios_logic GTest::gtest_main)
  target_compile_options(physics_scenarios_tests PRIVATE ${PLANNER_WARNINGS})
  gtest_discover_tests(physics_scenarios_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

# Host-tier tests: the module ABI (validator, refused fixtures, drop-in discovery), the model
# store, the script runner and planner-cli.
set(PLANNER_FIXTURE_MODULE_DIR ${CMAKE_BINARY_DIR}/test-fixtures/modules)
set(_fixtures wrong_abi:fixtures/wrong_abi.c missing_symbol:fixtures/missing_symbol.c
  throwing_create:fixtures/throwing_create.cpp crashing_create:fixtures/crashing_create.c)
set(_fixture_targets)
foreach(item ${_fixtures})
  string(REPLACE ":" ";" pair ${item})
  list(GET pair 0 name)
  list(GET pair 1 src)
  add_library(fixture_${name} MODULE ${src})
  target_include_directories(fixture_${name} PRIVATE ${PROJECT_SOURCE_DIR}/common/include)
  set_target_properties(fixture_${name} PROPERTIES OUTPUT_NAME fixture-${name} PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY ${PLANNER_FIXTURE_MODULE_DIR})
  list(APPEND _fixture_targets fixture_${name})
endforeach()

# One module built for other ABI versions: 1.0 (the plain 1u of the header before minors, and a
# create that wants exactly 1u back, as that SDK's did), a newer minor (1.7) and the next major.
# A folder of their own, so that the counts of the discovery tests above stay as they are.
set(PLANNER_ABI_FIXTURE_DIR ${CMAKE_BINARY_DIR}/test-fixtures/abi-modules)
foreach(item "abi_1_0:1u:EXACT" "abi_1_7:0x00070001u:ANY" "abi_2_0:2u:ANY")
  string(REPLACE ":" ";" parts ${item})
  list(GET parts 0 name)
  list(GET parts 1 version)
  list(GET parts 2 check)
  add_library(fixture_${name} MODULE fixtures/abi_version.c)
  target_include_directories(fixture_${name} PRIVATE ${PROJECT_SOURCE_DIR}/common/include)
  target_compile_definitions(fixture_${name} PRIVATE FIXTURE_ABI_VERSION=${version} FIXTURE_ID="${name}")
  if(check STREQUAL "EXACT")
    target_compile_definitions(fixture_${name} PRIVATE FIXTURE_EXACT_HOST)
  endif()
  set_target_properties(fixture_${name} PROPERTIES OUTPUT_NAME fixture-${name} PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY ${PLANNER_ABI_FIXTURE_DIR})
  list(APPEND _fixture_targets fixture_${name})
endforeach()

# Hostile modules (a forged verdict, a process left holding the pipes, a crashing command), in a
# folder of their own so that discovering the fixtures above stays quick.
set(PLANNER_HOSTILE_MODULE_DIR ${CMAKE_BINARY_DIR}/test-fixtures/hostile-modules)
foreach(name forged_result lingering_child crashing_call)
  add_library(hostile_${name} MODULE hostile/${name}.c)
  target_include_directories(hostile_${name} PRIVATE ${PROJECT_SOURCE_DIR}/common/include)
  set_target_properties(hostile_${name} PROPERTIES OUTPUT_NAME hostile-${name} PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY ${PLANNER_HOSTILE_MODULE_DIR})
  list(APPEND _fixture_targets hostile_${name})
endforeach()
target_link_libraries(hostile_crashing_call PRIVATE Threads::Threads)

# The well-behaved fixture is a module like any other, built with the SDK's own helper.
set(PLANNER_MODULE_OUTPUT_DIR ${PLANNER_FIXTURE_MODULE_DIR})
planner_add_module(echo NO_INSTALL SOURCES fixtures/echo_module.cpp TARGET fixture_echo)
list(APPEND _fixture_targets fixture_echo)

planner_add_test_dir(host_core_tests ${CMAKE_CURRENT_SOURCE_DIR}/core planner_host_core planner_cli_args planner_test_support)
get_property(_all_modules GLOBAL PROPERTY PLANNER_MODULE_TARGETS)
target_include_directories(host_core_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/common/geometry)
add_dependencies(host_core_tests ${_fixture_targets} ${_all_modules} planner-cli planner-module-probe)
target_compile_definitions(host_core_tests PRIVATE
  PLANNER_FIXTURE_MODULE_DIR="${PLANNER_FIXTURE_MODULE_DIR}"
  PLANNER_HOSTILE_MODULE_DIR="${PLANNER_HOSTILE_MODULE_DIR}"
  PLANNER_ABI_FIXTURE_DIR="${PLANNER_ABI_FIXTURE_DIR}"
  PLANNER_MODULE_DIR="${CMAKE_BINARY_DIR}/bin/modules"
  PLANNER_BIN_DIR="${CMAKE_BINARY_DIR}/bin")

if(PLANNER_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
else()
  planner_test_unavailable(Desktop.GuiTests "the desktop is not built (-DPLANNER_BUILD_GUI=OFF): no window, panel or picking test")
endif()

# A module built against the installed SDK, outside this tree, loads into this host.
add_test(NAME SDK.OutOfTreeModuleBuildsAndLoads
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/out-of-tree/run.sh ${CMAKE_BINARY_DIR})
set_tests_properties(SDK.OutOfTreeModuleBuildsAndLoads PROPERTIES TIMEOUT 300)
# scripts/new-module.sh's module (modules/_template/), made in a temporary folder, built against
# the installed SDK, tested, run through planner-cli and (with the desktop) its panel in headless
# Chromium: ~13 s with a warm ccache, ~28 s cold (one compile of the template), +7 s for the panel.
add_test(NAME SDK.NewModuleTemplateBuildsAndAnswers
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/out-of-tree/new-module.sh ${CMAKE_BINARY_DIR})
set_tests_properties(SDK.NewModuleTemplateBuildsAndAnswers PROPERTIES TIMEOUT 300)

add_test(NAME Tiers.ModulesIncludeNoThirdPartyHeaders
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_module_includes.sh ${PROJECT_SOURCE_DIR}/modules)

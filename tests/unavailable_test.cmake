# planner_test_unavailable(NAME REASON): the test NAME cannot run on this machine (a tool, library
# or build part is missing). Where every test must run (PLANNER_REQUIRE_ALL_TESTS: scripts/test.sh,
# CI) the configure step fails, naming each such test, so a green suite cannot hide one. Elsewhere
# NAME is registered DISABLED: CTest lists it under "The following tests did not run", and
# scripts/test.sh counts it, instead of it vanishing from the suite.
function(planner_test_unavailable name reason)
  if(PLANNER_REQUIRE_ALL_TESTS)
    # SEND_ERROR: configuring goes on, so one run names every missing piece.
    message(SEND_ERROR "${name} cannot run: ${reason} (PLANNER_REQUIRE_ALL_TESTS=ON: every test must run)")
    return()
  endif()
  message(STATUS "${name} will not run: ${reason}")
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "${reason}")
  set_tests_properties(${name} PROPERTIES DISABLED TRUE)
endfunction()

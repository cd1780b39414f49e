#pragma once
// What a GUI test needs (an X display, xdotool, the fat-grafting module): where every test must
// run (PLANNER_REQUIRE_ALL_TESTS: scripts/test.sh, CI) its absence fails the test, so a green
// suite cannot hide a stage that did not run; elsewhere the test skips, and CTest lists the skip
// under "The following tests did not run" (scripts/test.sh counts them).
#include <gtest/gtest.h>

#ifdef PLANNER_REQUIRE_ALL_TESTS
#define PLANNER_TEST_NEEDS(condition, why) \
    if (condition) {                       \
    } else                                 \
        GTEST_FAIL() << why << " (this build requires every test to run)"
#else
#define PLANNER_TEST_NEEDS(condition, why) \
    if (condition) {                       \
    } else                                 \
        GTEST_SKIP() << why
#endif

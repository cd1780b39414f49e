#pragma once
// Constants the tests share (one definition: the CI compiles several test files as one unit).

namespace planner::test {

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace planner::test

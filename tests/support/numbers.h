#pragma once
// Constants the tests share (one definition: the CI compiles several test files as one unit).

namespace planner::test {

inline constexpr double kPi = 3.14159265358979323846;
// Model units per millimetre for tests whose scenes are in decimetres (the shared head's unit).
inline constexpr double kDmPerMm = 0.01;

}  // namespace planner::test

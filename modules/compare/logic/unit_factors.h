#pragma once
// The store's decimetres to the millimetres the comparison measures in: one definition for
// the logic's files (CMake's unity build compiles several of them as one unit).
namespace planner::compare {

constexpr double kMmPerDm = 100.0;

}  // namespace planner::compare

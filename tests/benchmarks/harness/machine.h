#pragma once
#include <string>

namespace planner::bench {

// "2 cores, Intel(R) Xeon(R) ..., Release build, g++ 12.2" — printed at the top of every run.
std::string machineSummary();

}  // namespace planner::bench

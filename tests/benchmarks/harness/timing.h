#pragma once
// Wall time on a noisy 2-core machine: the median of repeated runs.
#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace planner::bench {

inline double secondsOf(const std::function<void()>& work) {
    const auto start = std::chrono::steady_clock::now();
    work();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Runs `work` `repeats` times (at least once) and returns the median wall time in seconds.
inline double medianSeconds(int repeats, const std::function<void()>& work) {
    std::vector<double> times;
    for (int i = 0; i < std::max(1, repeats); ++i) times.push_back(secondsOf(work));
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

}  // namespace planner::bench

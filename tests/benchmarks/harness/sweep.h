#pragma once
// The solver sweep behind the run-time-versus-error tables (also used by the growth section).
#include <string>
#include <vector>

#include "measure.h"
#include "problems.h"

namespace planner::bench {

struct SweepPoint {
    std::string solver, family, knobs;  // family = one line on the plot
    Measured measured;
    Errors errors;
    bool pareto = false;
};

// Every solver over a sweep of its knobs, each run against `reference`.
std::vector<SweepPoint> sweepSolvers(const Problem& problem, const physics::SolveResult& reference, bool quick);

// The least median time of `solver`'s runs with e_x <= ex and e_V <= eV; +inf if none.
double timeToReach(const std::vector<SweepPoint>& points, const std::string& solver, double ex, double eV);

// The thesis's time for a region of about this size (5 s at ~2375, 15 s at ~8417; 0 otherwise).
double thesisSeconds(long long regionVertices);

}  // namespace planner::bench

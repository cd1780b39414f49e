#pragma once
// The stability stress matrix: problems pushed to extremes and the verdict on each run.
#include <string>
#include <vector>

#include "planner/physics/injection.h"
#include "problems.h"

namespace planner::bench {

struct Verdict {
    bool finite = true;
    double maxStrain = 0.0, eV = 0.0;
    std::string status;
    std::string verdict;  // "ok" (converged within bounds), "flagged" (a clear non-converged status), "FAIL"
    bool pass = true;
};

// Pass = finite, and either converged within bounds (e_V <= 1e-3, residual <= 1e-4 except for the
// thesis's PBD whose stop rule does not look at the residual, strain <= the problem's limit), or a
// status that says it did not (infeasible, invalid input, diverged, limits) with a message.
Verdict judge(const Problem& problem, physics::SolverKind kind, const physics::SolveResult& result);

// Degenerate and hostile variants of a problem.
Problem withZeroLengthEdge(const Problem& p);     // a free vertex moved onto a neighbour
Problem withZeroAreaTriangle(const Problem& p);   // a free vertex moved onto the line of two neighbours
Problem withInvertedTriangle(const Problem& p);   // a free vertex reflected through its opposite edge
Problem withFlippedLidTriangle(const Problem& p); // one fan-lid triangle's orientation reversed
Problem withScrambledStart(const Problem& p, double amplitude);  // rest lengths kept, start jittered (× mean edge)
Problem withFlattenedStart(const Problem& p);     // rest lengths kept, start squashed flat (y -> 0)

}  // namespace planner::bench

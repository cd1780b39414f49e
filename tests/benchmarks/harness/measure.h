#pragma once
// One solver run measured against a reference: the errors the run-time-versus-error tables report.
#include <string>

#include "planner/physics/injection.h"
#include "problems.h"

namespace planner::bench {

struct Errors {
    double ex = 0.0;        // RMS position error over the free vertices / max displacement of the reference
    double eV = 0.0;        // |V - V_target| / ΔV
    double ep = 0.0;        // |p - p_ref| / |p_ref|
    double residual = 0.0;  // normalised static residual (physics::injectionResidual)
    bool finite = true;
};

// The reference: the equilibrium solver converged to a normalised residual of 1e-10.
physics::SolveResult referenceSolution(const Problem& problem, double timeBudgetSeconds = 120.0);

Errors compare(const Problem& problem, const physics::SolveResult& run, const physics::SolveResult& reference);

// A measured run: the median wall time of `repeats` runs (a run slower than `singleAbove` seconds
// is not repeated — the noise of a 2-core machine is small against it), the last result kept.
struct Measured {
    physics::SolveResult result;
    double seconds = 0.0;
};
Measured measure(const Problem& problem, physics::SolverKind kind, const physics::SolveOptions& options, int repeats,
                 double singleAbove = 0.5);

// The largest edge strain (l - L)/L at x, over the problem's springs.
double maxEdgeStrain(const Problem& problem, const Vertices& x);

}  // namespace planner::bench

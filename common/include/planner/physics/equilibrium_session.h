#pragma once
// The equilibrium solver kept warm for one problem solved again and again at other target
// volumes (the desktop's live preview: each slider step is one solve). What depends on the
// problem's structure only is built once: the problem's preparation (springs, hinges, the deep
// layer), the Hessian's sparsity pattern with its scatter slots, the symbolic factorisation
// (CHOLMOD's analysis / the fill-reducing ordering) and the predictor's factorised Laplacian.
// With FactorReuse::None each solve still assembles and factorises the Hessian numerically at
// every Newton step, so its answer is bit for bit solveInjection's on the same problem at that
// target volume. FactorReuse::LastSolve also keeps the last numeric factorisation: a solve's
// first Newton step is then that factorisation's step refined by a few preconditioned CG
// iterations on the current Hessian (what the solver does between its own iterates anyway), and
// it factorises only when that step is refused. Near the last solve (a slider step) that saves
// the factorisation, most of a warm solve's time; the answer is the same to the tolerance, not
// bit for bit.
#include <memory>

#include "planner/export.h"
#include "planner/physics/injection.h"

namespace planner::physics {

namespace detail {
class EquilibriumStructure;
}

enum class FactorReuse { None, LastSolve };

class PLANNER_API EquilibriumSession {
public:
    // `problem`: as for solveInjection (its targetVolume is each solve's); `supernodal` as
    // SolveOptions::supernodal (fixed for the session). Throws std::invalid_argument with a
    // readable reason when the problem is malformed.
    EquilibriumSession(InjectionProblem problem, bool supernodal = true);
    ~EquilibriumSession();
    EquilibriumSession(const EquilibriumSession&) = delete;
    EquilibriumSession& operator=(const EquilibriumSession&) = delete;

    // solveInjection(problem at targetVolume, SolverKind::Equilibrium, options): the same answer
    // with FactorReuse::None (options.supernodal is the session's). On the calling thread; one
    // solve at a time.
    SolveResult solve(double targetVolume, const SolveOptions& options, FactorReuse reuse = FactorReuse::None);
    const InjectionProblem& problem() const;  // targetVolume: the last solve's

private:
    std::unique_ptr<detail::EquilibriumStructure> structure_;
};

}  // namespace planner::physics

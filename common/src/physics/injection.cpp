#include "planner/physics/injection.h"

#include <cmath>
#include <stdexcept>

#include "injection_prepared.h"

namespace planner::physics {

const char* solverName(SolverKind kind) {
    switch (kind) {
        case SolverKind::PbdThesis: return "pbd-thesis";
        case SolverKind::Xpbd: return "xpbd";
        case SolverKind::Equilibrium: return "equilibrium";
    }
    return "?";
}

bool parseSolverKind(const std::string& name, SolverKind& out) {
    for (SolverKind k : {SolverKind::PbdThesis, SolverKind::Xpbd, SolverKind::Equilibrium})
        if (name == solverName(k)) return out = k, true;
    return false;
}

const char* statusName(SolveStatus s) {
    switch (s) {
        case SolveStatus::Converged: return "converged";
        case SolveStatus::IterationLimit: return "iteration-limit";
        case SolveStatus::TimeLimit: return "time-limit";
        case SolveStatus::Cancelled: return "cancelled";
        case SolveStatus::Infeasible: return "infeasible";
        case SolveStatus::Diverged: return "diverged";
        case SolveStatus::InvalidInput: return "invalid-input";
    }
    return "?";
}

double injectionResidual(const InjectionProblem& problem, const Vertices& x, double& pressure) {
    const auto P = detail::prepare(problem);
    if (x.rows() != problem.closed.V.rows()) throw std::invalid_argument("injectionResidual: x must have #V rows");
    const auto r = detail::staticResidual(P, x);
    pressure = r.pressure;
    return r.value;
}

SolveResult solveInjection(const InjectionProblem& problem, SolverKind kind, const SolveOptions& options) {
    const std::string why = detail::validate(problem);
    SolveResult bad;
    bad.x = problem.closed.V;
    bad.status = SolveStatus::InvalidInput;
    if (!why.empty()) {
        bad.message = "Cannot simulate: " + why + ".";
        return bad;
    }
    try {
        SolveResult r = kind == SolverKind::Equilibrium ? detail::solveEquilibrium(problem, options)
                                                        : detail::solvePbd(problem, kind == SolverKind::Xpbd, options);
        detail::keepFinite(r, problem.closed.V);
        return r;
    } catch (const std::invalid_argument& e) {
        bad.message = std::string("Cannot simulate: ") + e.what();
        return bad;
    }
}

namespace detail {

void keepFinite(SolveResult& r, const Vertices& rest) {
    if (r.x.allFinite()) return;
    r.x = rest;
    r.status = SolveStatus::Diverged;
    r.message = "The simulation diverged (non-finite positions); the model was left unchanged.";
}

}  // namespace detail

}  // namespace planner::physics

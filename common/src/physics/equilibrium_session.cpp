#include "planner/physics/equilibrium_session.h"

#include <cmath>
#include <stdexcept>

#include "injection_prepared.h"

namespace planner::physics {

EquilibriumSession::EquilibriumSession(InjectionProblem problem, bool supernodal) {
    const std::string why = detail::validate(problem);
    if (!why.empty()) throw std::invalid_argument("Cannot simulate: " + why + ".");
    structure_ = std::make_unique<detail::EquilibriumStructure>(std::move(problem), supernodal);
}

EquilibriumSession::~EquilibriumSession() = default;

const InjectionProblem& EquilibriumSession::problem() const { return structure_->problem(); }

// The guards of solveInjection (injection.cpp), in the same order.
SolveResult EquilibriumSession::solve(double targetVolume, const SolveOptions& options, FactorReuse reuse) {
    SolveResult bad;
    bad.x = structure_->problem().closed.V;
    bad.status = SolveStatus::InvalidInput;
    if (!std::isfinite(targetVolume)) {
        bad.message = "Cannot simulate: the target volume must be finite.";
        return bad;
    }
    try {
        SolveResult r = structure_->solve(targetVolume, options, reuse == FactorReuse::LastSolve);
        detail::keepFinite(r, structure_->problem().closed.V);
        return r;
    } catch (const std::invalid_argument& e) {
        bad.message = std::string("Cannot simulate: ") + e.what();
        return bad;
    }
}

}  // namespace planner::physics

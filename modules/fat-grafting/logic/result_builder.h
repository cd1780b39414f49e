#pragma once
// Step 4: the new model (a copy of the step-1 model with the region's free vertices moved) and
// the numbers stored with it. Only the solver's free vertices are written back, converted
// m -> dm; every other vertex is copied, so it is bitwise the input's.
#include <string>
#include <vector>

#include "logic/injection_setup.h"
#include "logic/parameters.h"
#include "logic/prepared_region.h"
#include "planner/json.h"
#include "planner/mesh.h"
#include "planner/physics/injection.h"

namespace planner::fat_grafting {

struct SimulationResult {
    bool ok = false;             // a result the surgeon can keep
    std::string message;         // why not, or a warning
    TriMesh meshDm;              // the new model (empty unless ok)
    // Per vertex of meshDm: how far it moved (mm), 0 outside the region; what the view colours.
    std::vector<double> displacementMm;
    // The same with a sign: + outward (along the surface normal before the run), - inward. What
    // the view colours with a diverging map, so a dent is not told as a bump.
    std::vector<double> signedDisplacementMm;
    TriMesh closedBeforeM;       // the closed region as simulated, before and after (metres)
    TriMesh closedAfterM;
    Json report;                 // every number of step 4 (see buildResult)
    Json energy;                 // energyJson of the solved problem
};

// True when `solve` is usable: converged, or stopped by a limit with the volume within 0.1 % of ΔV.
bool acceptable(const InjectionSetup& setup, const physics::SolveResult& solve);

SimulationResult buildResult(const PreparedRegion& prepared, const InjectionSetup& setup,
                             const physics::SolveResult& solve, const Parameters& params);

// A saved session's result again, from its stored model (`resultDm`, the new model as
// buildResult made it) and report, on the region prepared again from the same markers and
// parameters. Throws std::runtime_error when the mesh is not that region's.
SimulationResult restoredResult(const PreparedRegion& prepared, const InjectionSetup& setup, const TriMesh& resultDm,
                                const Json& report, const Parameters& params);

// The signed displacement (mm, + outward) per vertex of `resultDm`, a result model of this
// region (another run's), as buildResult colours it. Throws std::runtime_error when the mesh
// is not that region's.
std::vector<double> signedDisplacementsMm(const PreparedRegion& prepared, const TriMesh& resultDm);

// ΔV = 0: the result is the input itself, without solving.
SimulationResult identityResult(const PreparedRegion& prepared, const InjectionSetup& setup, const Parameters& params);

// The metadata stored with the new model.
Json resultMetadata(const PreparedRegion& prepared, const SimulationResult& result, const Json& inputMetadata);

}  // namespace planner::fat_grafting

#pragma once
// Step 3: what the surgeon sets, with the checks that turn nonsense into a readable message.
#include <stdexcept>

#include "planner/geometry/closing.h"
#include "planner/json.h"
#include "planner/mesh.h"
#include "planner/physics/injection.h"

namespace planner::fat_grafting {

class ParameterError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

struct Parameters {
    double volumeCm3 = 10.0;          // ΔV; negative = liposuction
    geometry::Closing closing = geometry::Closing::Fan;
    physics::SolverKind solver = physics::SolverKind::Equilibrium;  // the fastest accurate one
    bool gravity = true;
    Vec3 gravityDirection = Vec3(0, -1, 0);  // model frame; +y is up on the scans
    double densityKgM3 = 900.0;       // injected fat (hydrostatic load); thesis: 600..1000
    double stiffnessNPerM = 50.0;     // every spring
    double damping = 0.05;            // [0,1], velocity damping of the PBD paths
    double tolerance = 1e-8;          // normalised residual
    double timeBudgetS = 30.0;        // the thesis's limit
    int maxIterations = 100000;
    double targetEdgeMm = 1.5;        // refinement of the region before simulating
    double tissueThicknessMm = 10.0;  // mass per area = 1000 kg/m³ × this (see injection_setup.h)
    double snapToleranceMm = 5.0;     // a marker farther than this from the surface is an error
    // Feasibility: the run is "infeasible" when the median spring strain (l - L)/L exceeds this
    // (1.0: the tissue would double in length). The median, not the maximum: the boundary cut
    // leaves a few very short edges (~0.03 mm on the head scan) that stretch far more than the
    // tissue around them (10 cm³ in the head's cheek: median 0.5, 90 % 0.95, max 21).
    double maxStrain = 1.0;
    // Step 2 (changing these needs region.confirm again): the outline's shape, and the band of
    // skin outside it that moves with the graft (its outer edge fixed), so that the graft
    // feathers into the unmoved skin instead of ending at a clamped rim.
    geometry::OutlineShape outline = geometry::OutlineShape::Smooth;
    double featherMm = 4.0;
};

// True when going from `a` to `b` changes the prepared region (it must be built again).
bool regionParametersDiffer(const Parameters& a, const Parameters& b);

// Applies the keys present in `patch` (names as in toJson) to a copy of `base` and returns it;
// throws ParameterError naming the key and the accepted range. Unknown keys are errors too.
Parameters applyParameters(const Parameters& base, const Json& patch);
Json toJson(const Parameters& p);
// The keys, their units and ranges, for commands().
Json parameterSchema();

}  // namespace planner::fat_grafting

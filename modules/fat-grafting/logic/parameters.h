#pragma once
// Step 3: what the surgeon sets, with the checks that turn nonsense into a readable message.
#include <string>

#include "planner/geometry/closing.h"
#include "planner/json.h"
#include "planner/mesh.h"
#include "planner/physics/injection.h"
#include "planner/sdk/parameter_table.h"

namespace planner::fat_grafting {

// A refused value: the message names the key, the accepted range and the unit.
using ParameterError = sdk::ParameterError;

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

    // The tissue model (advanced settings; `preset` sets them all at once):
    //   clinical (default): skin with bending, clamped at the unmoved skin by the ring of triangles
    //     outside the region, a deep layer under it, the hydrostatic load as a potential;
    //   thesis: the source system's membrane with a fixed rim, the column load and its PBD solver.
    std::string preset = "clinical";
    // Skin bending stiffness D = E t^3 / (12 (1 - nu^2)), N m. In vivo facial skin is reported at
    // E = 0.1-1 MPa (suction/indentation; Agache et al. 1980: 0.42-0.85 MPa by torsion; Diridollou
    // et al. 2000 suction: up to ~1 MPa), t = 1.5-2.5 mm (Chopra et al. 2015), so D spans
    // ~3e-5..1.2e-3 N m. The default is the accuracy oracle's (tests/benchmarks/fem_oracle): the
    // plate modulus of its skin layer, 2 mm at 150 kPa, nu = 0.45: 1.25e-4 N m; with the 10 mm
    // band it brings the phantom cheek within 2.8 mm max / 0.71 mm mean of the volumetric
    // reference (1e-3 and a 4 mm band: 5.6 / 1.24).
    double bendingStiffnessNm = 1.25e-4;
    bool clampedRim = true;               // bending hinges across the rim to the unmoved skin outside
    bool potentialLoad = true;            // hydrostatic load: potential (true) or the column load
    bool deepLayer = true;                // the one-sided foundation under the skin
    double deepLayerStiffnessNM3 = 1e9;   // N/m³ per m of penetration (see physics/injection.h)

    // Step 2 (changing these needs region.confirm again): the outline's shape, and the band of
    // skin outside it that moves with the graft (its outer edge fixed), so that the graft
    // feathers into the unmoved skin instead of ending at a clamped rim. 10 mm: the volumetric
    // reference lifts the skin to about 8 mm beyond the outline (tests/benchmarks/fem_oracle).
    geometry::OutlineShape outline = geometry::OutlineShape::Smooth;
    double featherMm = 10.0;
};

// True when going from `a` to `b` changes the prepared region (it must be built again).
bool regionParametersDiffer(const Parameters& a, const Parameters& b);

// The physical settings of a preset ("clinical" | "thesis"), applied to `p`; false if unknown.
bool applyPreset(const std::string& name, Parameters& p);

// Applies the keys present in `patch` (names as in toJson; a preset first) to a copy of `base`
// and returns it; throws ParameterError naming the key and the accepted range. Unknown keys are
// errors too. These three come from the one table, logic/parameter_table.h.
Parameters applyParameters(const Parameters& base, const Json& patch);
Json toJson(const Parameters& p);
// {key: {kind, unit, min, max, default, label, help, group, ...}}, for commands().
Json parameterSchema();

}  // namespace planner::fat_grafting

#pragma once
// From the prepared region (dm) and the step-3 parameters to the physics problem (m, kg).
//
// Tissue mass: the thesis gives the object a mass and shares it over the particles by the area
// of their triangles. It does not say which mass; here it is a layer of soft tissue
// (1000 kg/m³, like water) `tissue_thickness_mm` thick (default 10 mm) over the closed model,
// i.e. a surface density of 1000 × t kg/m², so every particle carries 1000·t·(its dual area).
// The fluid density ρ (density_kg_m3) is the injected fat's, used for the hydrostatic load.
//
// The tissue model (Parameters::preset; physics/injection.h states the energy):
// - clinical (default): the hydrostatic load as the potential ρ|g|∫_V h dV; quadratic bending of
//   the skin (D = bending_stiffness_n_m) over the closed model's skin triangles plus, with
//   clamped_rim, the surface triangles outside it that touch its fixed skin vertices (their other
//   vertices are appended to the problem as fixed, zero-mass vertices in no triangle: the hinges
//   across the rim keep the graft tangent to the unmoved skin); a deep layer under every skin
//   vertex along its rest outward normal (area-weighted surface normal): an injection may not push
//   skin inward at all (allowance 0), a liposuction (ΔV < 0) may draw it in by up to
//   tissue_thickness_mm; stiffness deep_layer_stiffness_n_m3 (1e9 N/m³: 10 kg/m² of tissue under
//   gravity sinks by 0.1 µm, a 10 N/m membrane tension over a 1 mm radius of curvature by 10 µm).
// - thesis: the source system's membrane, fixed rim, column load and pbd-thesis solver.
#include "logic/parameters.h"
#include "logic/prepared_region.h"
#include "planner/json.h"
#include "planner/physics/injection.h"

namespace planner::fat_grafting {

constexpr double kTissueDensityKgM3 = 1000.0;
// The solver's own guard is on the single most stretched edge; the short edges of the boundary
// cut make that one a poor measure, so it only catches runaway solves. The module judges
// feasibility by the median (Parameters::maxStrain).
constexpr double kSingleEdgeStrainGuard = 30.0;

struct InjectionSetup {
    physics::InjectionProblem problem;  // metres, kg
    double v0M3 = 0;                    // closed volume before
    double requestedM3 = 0;             // the surgeon's ΔV
    double solverDeltaM3 = 0;           // ΔV minus what the refinement already added
};

InjectionSetup makeInjection(const PreparedRegion& prepared, const Parameters& params);

// The energy that was solved, explicitly (DIR/region.json).
Json energyJson(const InjectionSetup& setup, const Parameters& params);

}  // namespace planner::fat_grafting

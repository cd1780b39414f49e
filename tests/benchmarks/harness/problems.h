#pragma once
// The benchmark problems: each builder returns a physics::InjectionProblem in SI units plus what
// the reports need (region size, the region's own triangles for Hausdorff distances, and for the
// analytic shapes the quantity the physics must reproduce).
//
// Choices (stated, not asked): fan closure; ΔV = 10 cm³ on the cheeks; the fat-grafting module's
// defaults — springs of 50 N/m, tissue mass 10 kg/m² (1000 kg/m³ × 10 mm) shared by area,
// gravity (0, -9.81, 0) with a hydrostatic load of 900 kg/m³ when gravity is on.
#include <optional>
#include <string>
#include <vector>

#include "planner/mesh.h"
#include "planner/physics/injection.h"

namespace planner::bench {

struct Problem {
    std::string name;                 // "cheek-scan", "cheek-sub1", "disc", "balloon", ...
    std::string description;
    physics::InjectionProblem injection;  // metres
    long long regionVertices = 0;     // vertices of the marked region (closed mesh minus the fan centre)
    long long freeVertices = 0;
    double deltaV = 0.0;              // m³
    int patchTriangles = 0;           // rows 0..patchTriangles-1 of injection.closed.F are the region
};

struct CheekOptions {
    int subdivisions = 0;             // 1->4 midpoint subdivisions of the whole scan before the region
    double targetEdgeMm = 0.0;        // > 0: refineRegion to this edge length instead (ring 10 x edge)
    double injectedCm3 = 10.0;
    bool gravity = false;             // off by default: the run-time-vs-error sweeps use the pure problem
    double stiffness = 50.0;          // N/m
};

// The shared head scan (/work/shared/models/lee-perry-smith-head.ply read as dm × 0.5) and the
// left-cheek markers tests/fixtures/head-left-cheek.mrk.json. nullopt when the scan is absent.
std::optional<Problem> headCheek(const CheekOptions& options);

// The project's own phantom head (resources/models/phantom-head.ply, mm) and its default left
// cheek (resources/models/phantom-left-cheek.mrk.json): runs without ../shared.
Problem phantomCheek(const CheekOptions& options);

// A flat disc patch (radius 2 cm, `rings` rings, fan-closed below, zero volume at rest) inflated
// by `injectedCm3`, no gravity. Analytic check: a pre-tension-free membrane follows Hencky's
// scaling p ∝ ΔV³ (see analyticDisc in main).
Problem discPatch(int rings, double injectedCm3, double stiffness = 50.0);

// A spherical balloon: icosphere (radius 2 cm) with a small bottom cap fixed (y < -0.95 R),
// no gravity, inflated by `injectedCm3`. Analytic check: the pressure of a uniform inflation,
// p = k ε ΣL² / (3 (1 + ε)² V0) with (1 + ε)³ = (V0 + ΔV)/V0 — Laplace's law p = 2T/R for a
// triangular spring lattice (tension T = √3 k ε / (1 + ε)).
Problem balloon(int subdivisions, double injectedCm3, double stiffness = 50.0);
double balloonLaplacePressure(const Problem& balloonProblem);

// The same problem on the 1->4 midpoint subdivision of its closed mesh (the thesis's
// mesh-independence test): same surface, same V0 and ΔV; the midpoints of boundary and fan edges
// are fixed, masses re-shared by area.
Problem subdivided(const Problem& problem);

// A copy with gravity (0, -9.81, 0) and the 900 kg/m³ hydrostatic load switched on or off.
Problem withGravity(const Problem& problem, bool on);

// A copy that accepts strains up to `maxStrain` before calling the run Infeasible. The cheeks need
// it: 10 cm³ in a 3 × 3.5 cm region stretches the median edge by ~50 %, and the slivers the region
// cut leaves along the boundary (edges down to 1/25 of the median) by up to ~30×.
Problem withMaxStrain(const Problem& problem, double maxStrain);

// The shared scan's cheek refined (refineRegion) to about `regionVertices` region vertices: the
// edge length is found by a few secant steps on log(count) against log(edge), since the region
// builder, not this harness, decides the region's area. nullopt when the scan is absent.
std::optional<Problem> headCheekOfSize(long long regionVertices, CheekOptions options);

// The thesis's region sizes.
constexpr long long kThesisSmall = 2375, kThesisLarge = 8417;

// Strips a problem down to the region surface in millimetres (for Hausdorff distances).
TriMesh regionSurfaceMm(const Problem& problem, const Vertices& x);

}  // namespace planner::bench

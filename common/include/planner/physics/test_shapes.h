#pragma once
// Small analytic meshes and ready injection problems, for tests, benchmarks and scenarios.
#include <vector>

#include "planner/export.h"
#include "planner/mesh.h"
#include "planner/physics/injection.h"

namespace planner::physics {

// Icosphere: subdivisions 0 -> 12 vertices, 3 -> 642 vertices / 1280 triangles. Outward, centred.
PLANNER_API TriMesh makeIcosphere(int subdivisions, double radius, const Vec3& centre = Vec3::Zero());

// Flat hexagonal-ring disc in the z = 0 plane (normal +z), `rings` rings: 1 + 3 rings (rings + 1)
// vertices (rings 28 -> 2437, rings 53 -> 8587), closed below by a fan: one extra vertex at the
// boundary's centroid joined to every boundary edge. fixed (out): boundary + fan centre.
// The closed mesh has zero volume at rest.
PLANNER_API TriMesh makeFanClosedDisc(double radius, int rings, std::vector<int>& fixed);

// A cloth: an n x n grid of the size side x side in the plane y = height, centred on (cx, cz).
PLANNER_API TriMesh makeClothGrid(int n, double side, double height, double cx = 0.0, double cz = 0.0);

struct DiscProblemOptions {
    double radius = 0.02;          // m
    int rings = 13;                // 1 + 3 r (r+1) patch vertices
    double injectedVolume = 2e-6;  // m^3 (2 cm^3)
    double stiffness = 50.0;       // N/m
    double tissueMass = 0.01;      // kg, spread by area
    double density = 0.0;          // kg/m^3
    Vec3 gravity = Vec3(0, -9.81, 0);
};
// The fat-grafting problem on the fan-closed disc.
PLANNER_API InjectionProblem makeDiscProblem(const DiscProblemOptions& options);

// An icosphere balloon with its lowest vertices (y < -0.7 r) fixed, inflated by `injectedVolume`.
PLANNER_API InjectionProblem makeBalloonProblem(int subdivisions, double radius, double injectedVolume,
                                                double stiffness, double mass);

}  // namespace planner::physics

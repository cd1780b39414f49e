#pragma once
// The source system's mass by area, on the geometry library's per-vertex areas.
#include "planner/export.h"
#include "planner/geometry/area.h"
#include "planner/mesh.h"

namespace planner::physics {

using geometry::vertexAreas;

// Returns #V masses = totalMass * (vertex area / total area), summing to totalMass. Unlike
// geometry::vertexMasses it never throws: a mesh of zero total area (or isolated vertices only)
// gets equal masses, so that a degenerate input in a solver has no zero mass by accident.
PLANNER_API Eigen::VectorXd massesByArea(const Vertices& V, const Triangles& F, double totalMass);

}  // namespace planner::physics

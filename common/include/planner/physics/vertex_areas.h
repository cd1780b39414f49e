#pragma once
// Per-vertex areas and the source system's mass by area.
#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::physics {

// V #V x 3, F #F x 3. Returns #V: a third of the area of every triangle around each vertex.
PLANNER_API Eigen::VectorXd vertexAreas(const Vertices& V, const Triangles& F);

// Returns #V masses = totalMass * (vertex area / total area), summing to totalMass. A mesh of zero
// total area (or isolated vertices only) gets equal masses so that nothing has zero mass by accident.
PLANNER_API Eigen::VectorXd massesByArea(const Vertices& V, const Triangles& F, double totalMass);

}  // namespace planner::physics

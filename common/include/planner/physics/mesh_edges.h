#pragma once
// The unique undirected edges of a triangle mesh (springs of a ParticleMesh).
#include <array>
#include <vector>

#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::physics {

// F  #F x 3. Returns each edge once as {i, j} with i < j, sorted (deterministic order).
PLANNER_API std::vector<std::array<int, 2>> uniqueEdges(const Triangles& F);

}  // namespace planner::physics

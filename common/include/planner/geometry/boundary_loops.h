#pragma once
#include <vector>

#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::geometry {

// The open boundary of a mesh: edges used by exactly one triangle, chained into closed
// loops. Each loop is ordered the way its triangle uses the edge (so the mesh lies to the
// left walking along it, seen from the outward side); the first vertex is not repeated.
// A closed mesh has none. Where a vertex has several boundary edges (a pinched boundary)
// the chaining takes them in order of appearance, so every boundary edge is still in
// exactly one loop.
PLANNER_API std::vector<std::vector<int>> boundaryLoops(const TriMesh& mesh);

}  // namespace planner::geometry

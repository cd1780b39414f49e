#pragma once
#include <array>
#include <vector>

#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::geometry {

// Every undirected edge once, as {smaller index, larger index}, sorted lexicographically.
PLANNER_API std::vector<std::array<int, 2>> uniqueEdges(const TriMesh& mesh);

}  // namespace planner::geometry

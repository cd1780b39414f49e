#pragma once
#include <array>
#include <vector>

#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::geometry {

// Every undirected edge once, as {smaller index, larger index}, sorted lexicographically.
// F: #F x 3. Collapsed triangle sides (a == b) give no edge.
PLANNER_API std::vector<std::array<int, 2>> uniqueEdges(const Triangles& F);
inline std::vector<std::array<int, 2>> uniqueEdges(const TriMesh& mesh) { return uniqueEdges(mesh.F); }

}  // namespace planner::geometry

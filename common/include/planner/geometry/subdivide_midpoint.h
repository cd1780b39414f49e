#pragma once
#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::geometry {

// 1->4 midpoint subdivision of every triangle. The new vertices sit at edge midpoints
// (flat), so the surface is exactly the same set of points; an edge shared by two triangles
// is split once. Output: the input's #V vertices first, unchanged, then one vertex per unique
// edge (in uniqueEdges order); 4·#F triangles, the four children of triangle t at rows
// 4t..4t+3, with t's orientation.
PLANNER_API TriMesh subdivideMidpoint(const TriMesh& mesh);

}  // namespace planner::geometry

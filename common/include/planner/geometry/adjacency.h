#pragma once
#include <vector>

#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::geometry {

// #V lists: the triangles (rows of F) touching each vertex, ascending.
PLANNER_API std::vector<std::vector<int>> vertexTriangles(const TriMesh& mesh);

// #V lists: the vertices sharing an edge with each vertex, ascending, without duplicates.
PLANNER_API std::vector<std::vector<int>> vertexNeighbours(const TriMesh& mesh);

}  // namespace planner::geometry

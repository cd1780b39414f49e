#pragma once
#include <string>

#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::geometry {

// True when the mesh is watertight (every edge in exactly two triangles), edge- and
// vertex-manifold (the triangles around every vertex form one fan), consistently oriented
// (each edge is used once in each direction) and has no degenerate index triangle (a vertex
// repeated in a row). `why`, when given, receives the first failure in words, or "".
PLANNER_API bool isClosedManifold(const TriMesh& mesh, std::string* why = nullptr);

}  // namespace planner::geometry

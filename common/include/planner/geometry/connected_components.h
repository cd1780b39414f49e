#pragma once
#include <Eigen/Core>

#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::geometry {

// #V vector of component ids (0..count-1, numbered in order of the first vertex) for the
// vertices connected through triangles; a vertex in no triangle is a component of its own.
// `count`, when given, receives the number of components.
PLANNER_API Eigen::VectorXi connectedComponents(const TriMesh& mesh, int* count = nullptr);

}  // namespace planner::geometry

#pragma once
// The springs of a ParticleMesh are the mesh's unique edges: the geometry library's.
#include "planner/geometry/edges.h"

namespace planner::physics {
using geometry::uniqueEdges;
}  // namespace planner::physics

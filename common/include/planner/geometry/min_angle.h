#pragma once
// Triangle quality: the smallest interior angle, the measure the regions issue sets its rim
// goals in (>= 20 degrees before a simulation, >= 10 after).
#include <vector>

#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::geometry {

// Smallest angle (degrees) over the triangles `rows` of F (#F x 3) with positions V (#V x 3);
// 0 for a degenerate one, 180 when `rows` is empty.
PLANNER_API double minAngleDegrees(const Vertices& V, const Triangles& F, const std::vector<int>& rows);

}  // namespace planner::geometry

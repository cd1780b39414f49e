#pragma once
#include <vector>

#include "planner/export.h"
#include "planner/geometry/region.h"

namespace planner::geometry {

// Refines `region` (and a ring of `ringWidth` around it, so the density changes gradually)
// until no region edge is longer than `targetEdge` (same unit as the surface), conformingly:
// no hanging vertices, the surface outside the refined zone untouched. Splits are at edge
// midpoints (flat), so the surface shape is kept exactly. Original vertices keep their indices;
// new ones are appended. The region's boundary loop is refined too and stays the boundary.
PLANNER_API Region refineRegion(const Region& region, double targetEdge, double ringWidth);

}  // namespace planner::geometry

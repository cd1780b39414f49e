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
// How: red-green refinement by edge marking, repeated until done. Each pass marks the region's
// edges longer than targetEdge, then adds the longest edge of every triangle with a marked edge
// (Rivara's longest-edge propagation: triangles are cut from the midpoint of their longest edge,
// so angles stay bounded, and the cuts spread outwards only as far as needed, which grades the
// density), and splits every triangle with a 1-, 2- or 3-edge pattern. The propagation stays
// inside the zone = region + the triangles whose vertices are all within `ringWidth` (along
// edges) of a region vertex; only when ringWidth is too small may a triangle just outside a
// region edge be split in two. Ring triangles are not themselves brought down to targetEdge.
// Rows of F that are not split keep their index; a split triangle keeps one piece in its row.
// Throws std::invalid_argument for a non-positive targetEdge or a negative ringWidth.
PLANNER_API Region refineRegion(const Region& region, double targetEdge, double ringWidth);

}  // namespace planner::geometry

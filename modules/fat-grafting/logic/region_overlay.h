#pragma once
// What the view draws of a confirmed region: its own (refined) triangles as a small mesh, and
// its outline as cut (the spline through the markers, on the surface). The region's triangle
// indices are rows of the refined surface, not of the model in the store: drawn on the stored
// model they would light up unrelated triangles.
#include "planner/geometry/region.h"
#include "planner/json.h"

namespace planner::fat_grafting {

// {"vertices": [[x, y, z], ...] (dm), "triangles": [[a, b, c], ...]}: the region's triangles,
// their vertices renumbered from 0.
Json regionMeshJson(const geometry::Region& region);
// The region's outline curve, [[x, y, z], ...] (dm); empty when it has none.
Json regionCurveJson(const geometry::Region& region);

}  // namespace planner::fat_grafting

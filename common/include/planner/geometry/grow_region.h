#pragma once
// The patch a simulation moves: the region and a band of the skin around it.
#include "planner/export.h"
#include "planner/geometry/region.h"

namespace planner::geometry {

struct GrownRegion {
    Region patch;               // region + band: triangles, vertices, its outer boundary loop (= fixed)
    double width = 0.0;         // the band width reached (surface unit): `width` asked, or less (see below)
};

// Adds to `region` the triangles outside its outline whose vertices all lie within `width`
// of the outline (straight distance to its polyline, for vertices reachable from it outside the
// region within 1.5 x `width` along edges), and any small pocket of the
// surface the band encloses, so that the patch stays a disc: one boundary loop, which becomes
// the fixed rim (`patch.fixed`), oriented with the patch's triangles as region.h says.
// Where the band would not be a disc (it reaches a hole or the scan's open border, or closes
// around a handle), the band of vertices within `width` along edges is tried, then the width is
// halved until one is; 0 returns the region itself.
// `patch.surface`, `curve` and `spanningArea` are the region's; `patch.area` is the patch's.
PLANNER_API GrownRegion growRegion(const Region& region, double width);

}  // namespace planner::geometry

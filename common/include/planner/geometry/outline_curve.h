#pragma once
// The smooth closed curve a surgeon means by a loop of markers: a closed centripetal
// Catmull-Rom spline through them (what 3D Slicer draws for a closed curve), sampled and
// projected onto the surface.
#include <vector>

#include "planner/export.h"
#include "planner/geometry/bvh.h"
#include "planner/geometry/surface_point.h"
#include "planner/mesh.h"

namespace planner::geometry {

// Points of the closed centripetal (alpha = 1/2) Catmull-Rom spline through `controls`
// (#controls >= 3, consecutive ones distinct), in order, the first control point first and
// not repeated at the end. Segment i (controls[i] -> controls[i+1]) is sampled with
// ceil(|chord| / spacing) points, the first of which is controls[i] itself, so every control
// point is a sample. `segmentOf` (out, optional) gives each sample's segment.
// Centripetal, because its segments neither cusp nor loop between unevenly spaced markers.
PLANNER_API std::vector<Vec3> closedCatmullRom(const std::vector<Vec3>& controls, double spacing,
                                               std::vector<int>* segmentOf = nullptr);

struct OutlinePoint {
    SurfacePoint point;  // on the surface
    int segment = 0;     // the marker segment it lies on: marker `segment` -> marker `segment + 1`
    bool marker = true;  // a marker itself (false: a sample of the curve between two markers)
};

// The spline through the markers' positions, every sample projected onto the surface near the
// previous sample's projection (a tracked closest point, so the projected curve stays on one
// sheet of the surface; `bvh` is a tree over that surface). The markers themselves are kept as
// they are (they already lie on the surface). The fallback of smoothOutlineAlong.
PLANNER_API std::vector<OutlinePoint> smoothOutline(const TriangleBvh& bvh, const std::vector<SurfacePoint>& markers,
                                                    double spacing);

// The same spline laid along paths that already lie on the surface (paths[i] runs from marker i
// to marker i+1, both included: the polygon outline's plane sections): the sample at fraction s
// of segment i is the point at that fraction of the path's length, moved by the spline's offset
// from the chord there and projected onto the surface near it. The offset is small and vanishes
// at the markers, so the curve stays on the sheet of the surface the path is on, where a
// projection of the spline alone can jump across a fold when markers are sparse on a curved face.
PLANNER_API std::vector<OutlinePoint> smoothOutlineAlong(const TriangleBvh& bvh, const std::vector<SurfacePoint>& markers,
                                                         const std::vector<std::vector<Vec3>>& paths, double spacing);

}  // namespace planner::geometry

#pragma once
// A closed model of a region, both ways of the source system.
#include <vector>

#include "planner/export.h"
#include "planner/geometry/region.h"
#include "planner/mesh.h"

namespace planner::geometry {

enum class Closing {
    Fan,         // one new vertex at the boundary's centre of mass (of the boundary curve, edges
                 // weighted by length), a triangle to every boundary edge
    DoubleLayer  // the region plus a copy with flipped triangles sharing the boundary vertices;
                 // volume 0 at the start. Where an interior edge joins two boundary vertices, the
                 // copy splits it at its midpoint (and fans its triangles around their centroid:
                 // both added, fixed vertices) so that the closed mesh stays manifold.
};

struct ClosedRegion {
    TriMesh mesh;                 // closed and outward-oriented, in the surface's unit; local indices
    std::vector<int> toSurface;   // local vertex -> region.surface vertex, or -1 for added vertices
    std::vector<int> fixed;       // local indices that must not move: the boundary, the fan centre,
                                  // and for DoubleLayer the whole copied layer
    std::vector<int> movable;     // local indices of the region's free (interior) vertices
    Closing closing = Closing::Fan;
};

PLANNER_API ClosedRegion closeRegion(const Region& region, Closing closing);

}  // namespace planner::geometry

#pragma once
// Which way a scan's triangles face. A scan whose triangles all face inward turns a graft into a
// dent; one whose triangles face both ways has no inside at all. Both are told apart here.
#include <array>

#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::geometry {

// Manifold edges (exactly two triangles) that both triangles run in the same direction: the
// orientation flips there. F #F x 3. `example` (optional, out) gets one such edge's vertices.
// Edges with three or more triangles (fins) are not counted: they are the region's to refuse.
PLANNER_API int inconsistentEdges(const Triangles& F, std::array<int, 2>* example = nullptr);

// sum over triangles of the area vector . (centroid - c), c the area-weighted centroid of the
// surface (V #V x 3, F #F x 3; unit^3). For a closed surface 3 x its signed volume whatever c;
// for an open surface only a hint (a face scan's is positive, a patch with a flap may not be).
PLANNER_API double outwardFlux(const Vertices& V, const Triangles& F);

}  // namespace planner::geometry

#pragma once
// A clean rim: isotropic remeshing of a region and of a ring around its outline.
#include "planner/export.h"
#include "planner/geometry/region.h"

namespace planner::geometry {

struct RemeshBandOptions {
    double targetEdge = 0;      // surface unit; > 0
    double ringWidth = 0;       // surface unit, >= 0: the ring outside the outline that must be of quality too
    double minAngleDeg = 20.0;  // the guarantee to reach
    // Vertices with index < inputVertexCount are the scan's own (never removed, they keep their
    // index). -1: inferred as buildRegion leaves them: the appended vertices are the tail of V
    // that lies on the outline (pass the scan's vertex count when you have it).
    int inputVertexCount = -1;
};

struct RemeshBandStats {
    // Over the region and the ring (outside triangles whose centroid is within ringWidth of the
    // outline polyline, Euclidean; that contains the ring along the surface).
    double minAngleDeg = 0;
    double minEdge = 0;
    double maxEdge = 0;
    int iterations = 0;
    int badTriangles = 0;              // region + ring triangles left below minAngleDeg
    double transitionMinAngleDeg = 0;  // the rest of the remeshed zone (the grading margin)
    double outlineDeviation = 0;       // max distance of an outline edge's points from the input outline polyline
    int zoneTriangles = 0;             // triangles of the remeshed zone in the output
};

// Input: a Region as buildRegion returns it (surface with the outline cut in as a closed vertex
// loop `boundaryLoop`, `triangles` the inside). Output: the same kind of Region (same field
// semantics as region.h, except that the scan's vertices inside the remeshed zone may have moved
// along the surface) whose region triangles and ring triangles (outside the outline, within
// ringWidth of it) are remeshed to edges of about targetEdge and angles of at least minAngleDeg.
//
// The remeshed zone = the region + the outside triangles of the input whose vertices are all
// within ringWidth + a grading margin (3 targetEdge + 2 input edges near the outline) of the
// outline polyline, reached from the region. In the margin the target edge grows linearly
// towards the input's edge length, so the zone meets the untouched mesh without a size jump.
// - Outside the zone nothing changes: vertices keep index and position, triangles their
//   vertices (and their rows, when the zone does not shrink in triangle count).
// - Scan vertices (index < inputVertexCount) are never removed and keep their index; inside
//   the zone (off the outline) they may slide along the surface. Appended vertices (the cut's
//   and the remesher's) are created, moved and removed freely, and renumbered compactly after
//   the scan's vertices.
// - The outline stays a closed edge loop between the region and the rest: its vertices stay on
//   the input outline polyline (split at arc-length midpoints, slid along it, collapsed along it
//   when the chord stays within 5% of targetEdge of the polyline). The outline's corners
//   (turning more than 20 degrees) and the scan's vertices on it stay where they are.
// - Every zone vertex is on the input surface (closest point projection onto the zone's input
//   triangles); no triangle turns over relative to the input surface; edges on the zone's
//   border and on an open boundary of the scan are never changed.
// How: Botsch & Kobbelt (2004) isotropic remeshing passes (split > 4/3 h, collapse < 4/5 h,
// valence flips, tangential smoothing + projection), then a quality pass on the triangles still
// below minAngleDeg (max-min-angle flips, collapses, hill-climbing vertex moves). Deterministic.
// Throws std::invalid_argument for a non-positive targetEdge, a negative ringWidth, or a region
// without a boundary loop.
PLANNER_API Region remeshBand(const Region& region, const RemeshBandOptions& options, RemeshBandStats* stats = nullptr);

}  // namespace planner::geometry

#pragma once
// A clean rim: isotropic remeshing of a region and of a ring around its outline.
#include "planner/export.h"
#include "planner/geometry/region.h"

namespace planner::geometry {

struct RemeshBandOptions {
    double targetEdge = 0;      // surface unit; > 0
    double ringWidth = 0;       // surface unit, >= 0: the ring outside the outline that must be of quality too
    double minAngleDeg = 20.0;  // the goal; RemeshBandStats::badTriangles says what stayed below it
    // Vertices with index < inputVertexCount are the scan's own (never removed, they keep their
    // index). -1: inferred as buildRegion leaves them: the appended vertices are the tail of V
    // that lies on the outline (pass the scan's vertex count when you have it: should the scan's
    // own last vertices lie on the outline, the inference counts them as appended).
    int inputVertexCount = -1;
};

struct RemeshBandStats {
    // Over the region and the ring (outside triangles whose centroid is within ringWidth of the
    // outline polyline, Euclidean; that contains the ring along the surface).
    double minAngleDeg = 0;
    double insideMinAngleDeg = 0;      // the region's own triangles only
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
// semantics as region.h, `curve` and `spanningArea` carried over, except that the scan's
// vertices inside the remeshed zone may have moved along the surface or left the triangles)
// whose region triangles and ring triangles (outside the outline, within ringWidth of it) are
// remeshed to edges of about targetEdge and angles of at least minAngleDeg.
//
// The remeshed zone = the region + the outside triangles of the input whose vertices are all
// within ringWidth + a grading margin (3 targetEdge + 2 input edges near the outline) of the
// outline polyline (Euclidean), reached from the region across the surface. From ringWidth +
// 1.5 targetEdge outwards the target edge grows linearly to the mean length of the zone's
// border edges, so the zone meets the untouched mesh without a size jump.
// - Outside the zone nothing changes: vertices keep index and position (bitwise), triangles
//   their vertices, and their rows too when the zone does not end with fewer triangles than it
//   started with (a dead row takes a new triangle; otherwise later rows shift).
// - Scan vertices (index < inputVertexCount) keep their index. In the band (region + ring + 1.5
//   targetEdge) they may slide along the surface (those on the outline along the outline), and
//   be taken out of the triangles by an edge collapse when the surface that replaces them passes
//   within 5% of targetEdge of them (they stay in V, unreferenced, where they were: the
//   result's vertex i is still the scan's vertex i). In the grading margin, on a crease of the
//   input (a triangle of the fan more than 30 degrees from the vertex's mean normal) or next to a
//   fold of the input (neighbouring triangles facing apart) they do not move. Where the scan is
//   finer than targetEdge / 2 or folds (a nostril's rim), an edge between two scan vertices may
//   therefore stay shorter than targetEdge / 2, and its triangles below minAngleDeg.
// - Appended vertices (the cut's and the remesher's) are created, moved and removed freely, and
//   renumbered compactly, in their old order, after the scan's vertices.
// - The outline stays a closed edge loop between the region and the rest, oriented as the input
//   loop: its vertices stay on the input outline polyline (split at arc-length midpoints, slid
//   along it, collapsed along it only when the new chord stays within 5% of targetEdge of the
//   polyline). Corners (turning more than 20 degrees) never slide.
// - Every vertex of the zone is on the input surface (closest point on the zone's input
//   triangles, only accepted within 60 degrees of the vertex's normal and h/2 of the point, so
//   that it never jumps to a nearby sheet such as the other lip); no operation leaves a
//   triangle more than 60 degrees from the input's normals at its vertices, or a degenerate one.
//   Edges on the zone's border and on an open boundary of the scan never change.
// How: Botsch & Kobbelt (2004) isotropic remeshing, 5 iterations (split > 4/3 h, collapse
// < 4/5 h, valence flips, tangential smoothing + projection), then up to 8 quality rounds on the
// triangles below minAngleDeg (0.75 minAngleDeg in the grading margin) or with an edge outside
// [0.52, 1.48] of its target: max-min-angle flips, collapse of the shortest edge, hill climbing
// of the vertices' fan min angle. Deterministic (no hashing, fixed orders).
// Throws std::invalid_argument for a non-positive targetEdge, a negative ringWidth, or a region
// without a boundary loop.
PLANNER_API Region remeshBand(const Region& region, const RemeshBandOptions& options, RemeshBandStats* stats = nullptr);

}  // namespace planner::geometry

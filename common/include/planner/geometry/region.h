#pragma once
// The region a surgeon outlines with markers.
#include <stdexcept>
#include <vector>

#include "planner/export.h"
#include "planner/geometry/surface_point.h"
#include "planner/mesh.h"

namespace planner::geometry {

// Fewer than 3 markers, a self-crossing loop, a loop that does not separate the surface,
// markers on different components: what() says which, in words a surgeon reads.
class RegionError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Region {
    // The input surface with the triangles that the boundary path cuts split along it.
    // Vertices 0..#V_in-1 are the input's, unchanged and in order; new vertices are appended.
    TriMesh surface;
    std::vector<int> vertices;      // region vertices (indices into surface.V), sorted
    std::vector<int> triangles;     // region triangles (rows of surface.F), sorted
    std::vector<int> boundaryLoop;  // ordered closed loop (first not repeated), oriented with the region's triangles
    std::vector<int> fixed;         // the vertices that must not move (= the boundary), sorted
    double area = 0.0;              // in the surface's unit squared
    int edgePathSegments = 0;       // marker-to-marker paths that fell back to mesh edges (see below)
    // The outline as intended, on the surface, in order (#curve x 3, the surface's unit): the
    // markers for the polygon outline, the projected spline samples for the smooth one. The
    // cut follows it through these points; between them it is the plane section (see below).
    std::vector<Vec3> curve;
    double spanningArea = 0.0;      // area of a fan spanning the outline (the plausibility yardstick)
};

enum class OutlineShape {
    Smooth,  // a closed centripetal Catmull-Rom spline through the markers, on the surface
    Polygon  // straight surface paths from marker to marker (the source system)
};

struct RegionOptions {
    OutlineShape shape = OutlineShape::Smooth;
    double spacing = 0.0;       // Smooth: spline sample spacing (surface unit); 0 = the mean edge length
    // Refuse an inside side whose area exceeds this many times the area of a fan spanning the
    // outline: a patch of a face is at most a deep bowl (a hemisphere is 2x its disc), whereas
    // an outline that failed to close around a patch "encloses" the rest of the head.
    double maxAreaRatio = 3.0;
    double mmPerUnit = 0.0;     // for messages: > 0 states areas in cm², else only their ratio
};

// How the outline is drawn, and why:
// - Markers become vertices first (an existing vertex when a marker is within 5% (barycentric)
//   of one, an edge split when within 3% of an edge, else a 1->3 split of its triangle).
// - Consecutive markers A, B are joined by the section of the surface with the plane through
//   A and B that contains the mean of their triangles' normals: on a smooth patch that is the
//   "straight line on the skin" a surgeon draws, whereas the shortest path along mesh edges
//   (Dijkstra) zig-zags with the triangulation and its area error does not vanish as the mesh
//   is refined. The section is walked triangle to triangle from A towards B, and every crossed
//   edge is split at the crossing, so the cut is conforming (no hanging vertex) and the surface
//   is unchanged as a set of points. Vertices within 5% of the mean edge length of the plane
//   count as on it (the path goes through them instead of leaving slivers); the mean is taken
//   over the markers' triangles, so that parts of the scan far away do not change the outline.
// - Where the section cannot be walked to B (an open boundary, a non-manifold edge, a branch
//   that misses B on a very irregular surface) that one segment falls back to the Dijkstra edge
//   path; edgePathSegments counts them.
// - Inside: on a closed surface the smaller side by area (a region is a patch of a face, never
//   most of the head); on an open surface the side that does not touch the surface's open
//   boundary (a scan's cut-off neck or back), and the smaller side if both or neither do.
//   The order of the markers (clockwise or not) therefore never matters.
// Errors (RegionError): fewer than 3 markers, two consecutive markers at the same place (or on
// the same vertex), markers on different connected parts, an outline that crosses or touches
// itself, an outline that does not separate the surface (around a handle or tube).
//
// With options (the module's way):
// - Smooth outline: the spline is sampled at `spacing` and laid along the polygon outline's own
//   surface paths (outline_curve.h), and the samples are joined as above (consecutive samples
//   on one vertex merged, the edge path where a section runs far round between two of them),
//   so the boundary is smooth and has no corner at the markers; crossings are found on the cut
//   itself (two paths sharing a vertex), so a simple loop over a fold is accepted; a cut that
//   strays from its curve (round a fold or a thin part) is refused naming the two markers.
// - An inside that touches an open edge of the scan (a hole, or the border of a face-only
//   scan) while the outside does too is refused: the region would contain a hole, and no
//   volume of a region with a hole is meaningful. So is an inside with a non-manifold edge (three
//   or more triangles: a fin, a triangle stored twice), which has no single inside either.
//   A triangle with a repeated corner inside is refused as degenerate (a triangle of no area
//   with three corners is not: it does not change the result, triangle_defects.h).
// - On a closed surface a hole or fin inside the outline leaves the outside as the only side
//   without an open edge; when that side is implausibly large (below) and the other one is not,
//   the other side's hole or fin is what is refused, not the outline.
// - An inside far larger than a surface spanning the outline (maxAreaRatio) is refused: the
//   outline did not close around a patch ("leaks").
//
// Joins consecutive markers (and the last to the first) by paths on the surface and returns
// the part of the surface inside the loop. On a closed surface the inside is the smaller side
// by area. Throws RegionError. The two-argument form is the source system's polygon outline
// (RegionOptions{OutlineShape::Polygon}).
PLANNER_API Region buildRegion(const TriMesh& surface, const std::vector<SurfacePoint>& markers);
PLANNER_API Region buildRegion(const TriMesh& surface, const std::vector<SurfacePoint>& markers,
                               const RegionOptions& options);

}  // namespace planner::geometry

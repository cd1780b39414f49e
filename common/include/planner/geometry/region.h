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
};

// Joins consecutive markers (and the last to the first) by paths on the surface and returns
// the part of the surface inside the loop. On a closed surface the inside is the smaller side
// by area. Throws RegionError.
PLANNER_API Region buildRegion(const TriMesh& surface, const std::vector<SurfacePoint>& markers);

}  // namespace planner::geometry

#pragma once
// Triangles a scan should not have: degenerate ones (a corner repeated, or no area: three
// corners on a line or at one point) and duplicates (the same three vertices as another
// triangle, facing either way). Reading a mesh warns of each kind. Inside a region a repeated
// corner or a duplicate breaks it (a self-edge, non-manifold edges) and is refused there; a
// triangle of no area with three corners does not (measured on the phantom: the same graft
// within 0.1 %, all three solvers), only the result keeps a triangle as thin as it was.
#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::geometry {

struct TriangleDefects {
    int repeatedCorner = 0;        // triangles with two corners on one vertex
    int firstRepeatedCorner = -1;  // the lowest such triangle's index
    int zeroArea = 0;              // triangles of three corners and no area
    int firstZeroArea = -1;
    int duplicate = 0;             // triangles whose vertices an earlier triangle has too
    int firstDuplicate = -1;       // the lowest such triangle's index...
    int duplicateOf = -1;          // ...and the earlier one it repeats
};

// V #V x 3, F #F x 3. "No area": twice the area at most 1e-12 of the squared diagonal of the
// mesh's bounding box (far below any scan's resolution, above rounding of a straight line).
PLANNER_API TriangleDefects findTriangleDefects(const Vertices& V, const Triangles& F);

}  // namespace planner::geometry

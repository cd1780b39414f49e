#pragma once
#include <vector>

#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::geometry {

struct VolumeBetweenOptions {
    // Midpoint subdivisions of A's region before it is projected onto B (each divides the chord
    // error of B's curvature by about 4; the region's surface itself does not change).
    int subdivisions = 1;
    // A ray farther than this from B (A's unit) counts as a miss; 0 = no limit.
    double maxDistance = 0.0;
};

struct VolumeBetweenSurfaces {
    double volume = 0.0;         // A's unit cubed; > 0 where B lies outside A (on the side A's normals point to)
    double area = 0.0;           // area of A's region, A's unit squared
    int samples = 0;             // vertices of the (subdivided) region projected onto B
    int fallbacks = 0;           // of them, the ones whose line along A's normal missed B near by: B's closest point used
    int uncovered = 0;           // of those, the ones beside B's open boundary (B does not reach under them)
};

// The signed volume between surface A, inside a region of its triangles (e.g. a Region's
// `triangles` of a marker outline on A), and surface B, for any two triangulations and for open
// surfaces.
//
// Convention: B is projected onto A along A's normals. Every vertex of A's region (subdivided
// `subdivisions` times) is moved to where the ray along its angle-weighted vertex normal (both
// directions, the nearest hit) meets B's triangles; that gives a copy of the region lying on B
// with A's connectivity, and the volume is that of the closed surface made of the copy, the
// region reversed, and the ruled band along the outline between them (volume_between.h): the
// solid between A and B inside the prism that A's normals raise over the outline. It is exact
// for curved A (no "distance times area" approximation), whatever B's triangulation.
// Error: B between the projected samples is replaced by chords, second order in the sample
// spacing relative to B's curvature (the tests' 2 mm high, 19 mm radius bump on the phantom's
// 4 mm facets, one subdivision: within 0.1 %); a hit farther than 4x B's closest distance is
// taken for another sheet of B and ignored; where the line misses, B's closest point is used
// (`fallbacks`), and where B ends beside the region those are counted in `uncovered` and stay
// where they are (they add nothing: the volume covers only where B reaches under A's region).
// regionTriangles: rows of a.F; empty = every triangle. Throws std::invalid_argument for an empty
// mesh or a triangle index out of range.
PLANNER_API VolumeBetweenSurfaces volumeBetweenSurfaces(const TriMesh& a, const std::vector<int>& regionTriangles,
                                                        const TriMesh& b, const VolumeBetweenOptions& options = {});

}  // namespace planner::geometry

#pragma once
#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::geometry {

// Signed volume enclosed by a closed, consistently oriented mesh: the sum of the signed
// tetrahedra from every triangle to one common point. That point is the centroid of the
// vertices rather than the origin, so a mesh far from the origin loses no digits to
// cancellation; for a closed mesh the result does not depend on the point. Positive for
// outward (counter-clockwise seen from outside) triangles. Mesh unit cubed.
PLANNER_API double signedVolume(const TriMesh& mesh);

// Six times the signed volume of the tetrahedra from `o` to every triangle (V #V x 3, F #F x 3):
// the sum both signedVolume and volumeBetween are made of.
PLANNER_API double sixTimesVolumeAbout(const Vertices& V, const Triangles& F, const Vec3& o);

}  // namespace planner::geometry

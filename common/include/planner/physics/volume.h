#pragma once
// Signed volume of a closed triangle mesh and its gradient (the source system's volume kernel).
//   V(p) = (1/6) sum_t (p_t0 x p_t1) . p_t2      (positive for an outward-oriented mesh)
//   dV/dp_i = (1/6) sum_{t containing i} (p_next x p_nextnext)   (the other two in cyclic order)
// Coordinates are taken relative to `origin`: the result does not depend on it for a closed
// mesh, but a nearby origin avoids cancellation on models far from (0,0,0).
#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::physics {

// V  #V x 3, F  #F x 3. Returns the signed volume.
PLANNER_API double closedVolume(const Vertices& V, const Triangles& F, const Vec3& origin = Vec3::Zero());

// V  #V x 3, F  #F x 3; grad (out) #V x 3. Returns the volume as well (same pass).
PLANNER_API double closedVolumeGradient(const Vertices& V, const Triangles& F, Vertices& grad,
                                        const Vec3& origin = Vec3::Zero());

}  // namespace planner::physics

#pragma once
// The quadratic bending of bending.h as a PBD / XPBD constraint, one per hinge: the vector
//   C(x) = sqrt(w_e) * sum_{j=0..3} k_j (x_j - X_j)            (3-vector, linear in x)
// whose energy 1/(2 alpha) |C|^2 with compliance alpha = 1/D is the hinge's term of E_b exactly.
// grad_{x_j} C = sqrt(w_e) k_j I3, so the 3 x 3 system of a projection is diagonal: one scalar
// denominator, and a projection meets the (linear) constraint in one step (PBD with s = 1,
// XPBD with alpha = 0). Pure kernels: inputs const, corrections out (last), as constraints.h.
#include <array>

#include "planner/export.h"
#include "planner/mesh.h"
#include "planner/physics/bending.h"

namespace planner::physics {

// x, X: the hinge's 4 vertices now and at rest (order of BendingHinge::v); w: their inverse
// masses. Returns false (outputs zero) when no vertex can move or the hinge has no weight.
// XPBD: lambda is the hinge's multiplier so far in this step, dlambda (out) is to be added.
PLANNER_API bool projectBendingXpbd(const BendingHinge& hinge, const std::array<Vec3, 4>& x,
                                    const std::array<Vec3, 4>& X, const std::array<double, 4>& w, double alphaTilde,
                                    const Vec3& lambda, std::array<Vec3, 4>& dp, Vec3& dlambda);

// PBD: the correction scaled by stiffness in [0, 1].
PLANNER_API bool projectBendingPbd(const BendingHinge& hinge, const std::array<Vec3, 4>& x,
                                   const std::array<Vec3, 4>& X, const std::array<double, 4>& w, double stiffness,
                                   std::array<Vec3, 4>& dp);

}  // namespace planner::physics

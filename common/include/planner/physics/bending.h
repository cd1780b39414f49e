#pragma once
// Bending of the skin: the quadratic (linear-plate) bending energy of Bergou, Wardetzky, Harmon,
// Zorin & Grinspun, "A quadratic bending model for inextensible surfaces" (SGP 2006), applied to
// the displacement u = x - X from the rest shape X:
//   E_b(x) = D/2 * sum_hinges w_e |sum_{j=0..3} K_ej u_j|^2   ~=  D/2 * int |Laplace(u)|^2 dA,
// the small-deflection Kirchhoff plate (D = E t^3 / (12 (1 - nu^2)), N m) on the curved rest
// surface. A hinge is an interior edge (v0, v1) of the bending triangles with opposite vertices
// v2, v3; K_e = (c03 + c04, c01 + c02, -c01 - c03, -c02 - c04) are cotangents of the rest angles
// (Bergou's notation) and w_e = 1 / (A0 + A1) with the rest areas of the two triangles (Bergou's
// 3 / (A0 + A1) over 3, so that the sum is the plate's integral, see bending.cpp). The weights
// are computed once at rest, so the Hessian is constant (D w_e K_ei K_ej I3 per vertex pair) and
// Newton sees a quadratic; it also stiffens the tangential directions in which a slack membrane
// has none. Exact for the plate's small deflections; for large rotations of a curved rest shape it
// overestimates (a rigid rotation costs energy), which the fixed rim rules out here.
#include <array>
#include <vector>

#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::physics {

struct BendingHinge {
    std::array<int, 4> v{};      // v0, v1 = the edge; v2, v3 = the opposite vertices
    std::array<double, 4> k{};   // K_e (dimensionless)
    double weight = 0.0;         // 1 / (A0 + A1), 1/m^2
};

// The hinges of the interior edges of F (#F x 3, rows indexing X #V x 3) at rest X. Edges with
// one triangle (the patch's border) or more than two (non-manifold) carry no hinge; degenerate
// triangles (zero area) are skipped.
PLANNER_API std::vector<BendingHinge> bendingHinges(const Vertices& X, const Triangles& F);

// E_b (J) at x (#V x 3) for rest X, stiffness D (N m). grad (out, optional) #V x 3 is ADDED to.
PLANNER_API double bendingEnergy(const std::vector<BendingHinge>& hinges, const Vertices& X, const Vertices& x,
                                 double D, Vertices* grad);

}  // namespace planner::physics

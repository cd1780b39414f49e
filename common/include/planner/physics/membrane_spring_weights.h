#pragma once
// Springs that approximate one elastic membrane whatever the triangulation (Van Gelder 1998,
// "Approximate simulation of elastic membranes by triangulated spring meshes"): spring e gets the
// weight
//   w_e = (2 / sqrt 3) * sum_{T in F, e in T} A_T / L_e^2,  clamped to [1e-2, 1e2]
// (A_T the triangle's area, L_e the edge's length, both at rest). An interior edge between
// equilateral triangles weighs 1 (a border edge, with one triangle, 1/2): the uniform network,
// 2D Young's modulus 2k / sqrt 3, Poisson's ratio 1/3. Elsewhere a short edge between large
// triangles carries more and a long one less, so that a uniform (equibiaxial) stretch stores the
// continuum's energy on any triangulation; under shear or a uniaxial stretch the match is only
// approximate (Van Gelder), but far closer than uniform springs, which make a denser or
// sliver-rich patch of the same skin stiffer. The clamp keeps a near-degenerate triangle (a
// sliver of the scan) from making one spring 1e12 times stiffer than the rest.
#include <array>
#include <vector>

#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::physics {

// V #V x 3 rest positions, F #F x 3 the triangles the membrane is made of, edges #E vertex pairs.
// Returns #E weights; an edge in no triangle of F, or of zero length, gets 1 (it is not part of
// the membrane: a spring of its own). Throws std::invalid_argument on an index out of range.
PLANNER_API Eigen::VectorXd membraneSpringWeights(const Vertices& V, const Triangles& F,
                                                  const std::vector<std::array<int, 2>>& edges);

}  // namespace planner::physics

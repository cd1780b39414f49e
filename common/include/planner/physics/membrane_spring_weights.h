#pragma once
// Springs that model one elastic membrane whatever the triangulation (Van Gelder 1998,
// "Approximate simulation of elastic membranes by triangulated spring meshes"): spring e gets the
// weight
//   w_e = (2 / sqrt 3) * sum_{T in F, e in T} A_T / L_e^2
// (A_T the triangle's area, L_e the edge's length, both at rest). On equilateral triangles every
// w_e is 1 (the uniform network, 2D Young's modulus 2k / sqrt 3, Poisson's ratio 1/3); elsewhere a
// short edge between large triangles carries more, a long one less, so the membrane's stiffness
// per area does not depend on how the surface was cut into triangles (uniform springs make a
// denser or sliver-rich patch of the same skin stiffer).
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

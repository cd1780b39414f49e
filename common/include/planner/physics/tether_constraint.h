#pragma once
// Long-range attachments (Kim, Chentanez and Mueller 2012, "Long range attachments"): a particle
// may be no farther from a fixed anchor than its rest distance along the cloth, a one-sided
// constraint C(x) = |x - a| - L <= 0. A heavy object on a light pinned cloth pulls on a chain of
// distance constraints that Gauss-Seidel relaxes only one edge per sweep, so the cloth stretches
// far beyond its rest length and never settles; a tether carries the load to the anchor in one
// projection. The anchor never moves (infinite mass), so the projection is the particle's alone.
// Pure kernel: inputs const, correction out (last), as constraints.h.
#include <vector>

#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::physics {

struct Tether {
    int vertex = 0;         // the particle held
    int anchor = 0;         // a fixed particle of the same mesh (inverse mass 0)
    double maxLength = 0;   // rest distance from the anchor, m
};

// x: the particle, a: its anchor. Returns false (dx zero) while |x - a| <= maxLength.
PLANNER_API bool projectTether(const Vec3& x, const Vec3& a, double maxLength, Vec3& dx);

// One tether from every free vertex to every fixed vertex of a cloth whose rest shape V (#V x 3)
// is flat, so the straight distance is the distance along the cloth (a curved rest shape needs
// geodesic lengths instead). invMass: #V, 0 = fixed. slack: a fraction of stretch allowed
// beyond the rest distance (0 = none).
PLANNER_API std::vector<Tether> tethersToFixedVertices(const Vertices& V, const Eigen::VectorXd& invMass,
                                                       double slack = 0.0);

}  // namespace planner::physics

#pragma once
// Hydrostatic pressure of the fluid that fills a closed mesh (the source system's pressure model):
//   F_i = rho * |g| * h_i * A_i   along gravity,
// A_i = a third of the area of the triangles around i, h_i = the length of the fluid column above
// i: the distance along -g to the first triangle of the closed mesh itself that the upward ray
// leaves the interior through (a hit on a downward-facing triangle means the ray runs outside:
// h = 0). The ray query uses a uniform 2D grid over the plane orthogonal to gravity, rebuilt per
// call (O(#F) build, O(1) expected per query), not the thesis's nearest-vertex shortcut.
#include <array>
#include <vector>

#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::physics {

// Upward ray casts against the triangles of one mesh, for one gravity direction.
class PLANNER_API UpwardRayCaster {
public:
    // V #V x 3, F #F x 3; up: any non-zero vector (normalised here).
    UpwardRayCaster(const Vertices& V, const Triangles& F, const Vec3& up);
    // Height of the fluid column above vertex `vertex` (triangles around it are skipped); 0 if the
    // ray leaves the mesh to the outside or hits nothing.
    double columnHeight(int vertex) const;

private:
    const Vertices& V_;
    const Triangles& F_;
    Vec3 up_, e1_, e2_;
    double minU_ = 0, minV_ = 0, cell_ = 1;
    int nu_ = 1, nv_ = 1;
    std::vector<int> cellStart_, cellTris_;
};

// V #V x 3, F #F x 3, areas #V (vertexAreas). forces (out) #V x 3, N. density kg/m^3, gravity m/s^2.
// Zero forces when density or gravity is zero.
PLANNER_API void hydrostaticForces(const Vertices& V, const Triangles& F, const Eigen::VectorXd& areas,
                                   double density, const Vec3& gravity, Vertices& forces);

}  // namespace planner::physics

namespace planner::physics {

// The hydrostatic load as a potential: the weight of the fluid that fills the closed mesh,
//   E_h(x) = rho |g| int_V h dV,   h = up . (p - origin),  up = -g / |g|,
// in closed form over the triangles by the divergence theorem (int_V h dV = 1/2 oint h^2 up.n dA):
//   E_h = rho |g| / 24 * sum_T (up . N_T) (h_a^2 + h_b^2 + h_c^2 + h_a h_b + h_b h_c + h_c h_a),
// N_T = (b - a) x (c - a). Its negative gradient is the hydrostatic pressure -rho |g| h n dA on the
// walls (relative to the level of `origin`; a constant part of the pressure is the volume
// constraint's multiplier), summing to the fluid's weight rho V g for any closed mesh. Unlike the
// ray-cast column load it is smooth and has a Hessian, so Newton converges quadratically with it.
// V #V x 3, F #F x 3 closed and outward-oriented. grad (out, optional) #V x 3 is ADDED to.
PLANNER_API double hydrostaticPotential(const Vertices& V, const Triangles& F, double density, const Vec3& gravity,
                                        const Vec3& origin, Vertices* grad);

// The 3x3 blocks d2E_h / dx_i dx_j (i, j = the triangle's corners 0..2) of triangle t, for the
// Hessian: H[3 * i + j] is the block of row corner i, column corner j (H[3 j + i] = H[3 i + j]^T).
PLANNER_API void hydrostaticPotentialTriangleHessian(const Vertices& V, const Triangles& F, Eigen::Index t,
                                                     double density, const Vec3& gravity, const Vec3& origin,
                                                     std::array<Eigen::Matrix3d, 9>& H);

}  // namespace planner::physics

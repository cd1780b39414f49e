// The hydrostatic load as a potential (see hydrostatic.h). Per triangle, with u = up, heights
// h_j = u.(x_j - o), N = a x b + b x c + c x a = (b - a) x (c - a) and S = sum h_j^2 + sum_{i<j} h_i h_j:
//   f = rho g / 24 (u.N) S,  df/dx_i = rho g / 24 [S (x_{i+1} - x_{i+2}) x u + (u.N)(2 h_i + h_{i+1} + h_{i+2}) u].
#include <cmath>

#include "planner/physics/hydrostatic.h"

namespace planner::physics {
namespace {

Eigen::Matrix3d skew(const Vec3& v) {
    Eigen::Matrix3d m;
    m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return m;
}

}  // namespace

double hydrostaticPotential(const Vertices& V, const Triangles& F, double density, const Vec3& gravity,
                            const Vec3& origin, Vertices* grad) {
    const double g = gravity.norm();
    if (density == 0.0 || g == 0.0) return 0.0;
    const Vec3 u = -gravity / g;
    const double c = density * g / 24.0;
    double e = 0.0;
    for (Eigen::Index t = 0; t < F.rows(); ++t) {
        const Vec3 p[3] = {V.row(F(t, 0)).transpose() - origin, V.row(F(t, 1)).transpose() - origin,
                           V.row(F(t, 2)).transpose() - origin};
        const double h[3] = {u.dot(p[0]), u.dot(p[1]), u.dot(p[2])};
        const double uN = u.dot((p[1] - p[0]).cross(p[2] - p[0]));
        const double S = h[0] * h[0] + h[1] * h[1] + h[2] * h[2] + h[0] * h[1] + h[1] * h[2] + h[2] * h[0];
        e += c * uN * S;
        if (!grad) continue;
        for (int i = 0; i < 3; ++i) {
            const int j = (i + 1) % 3, k = (i + 2) % 3;
            const Vec3 gi = c * (S * (p[j] - p[k]).cross(u) + uN * (2 * h[i] + h[j] + h[k]) * u);
            grad->row(F(t, i)) += gi.transpose();
        }
    }
    return e;
}

void hydrostaticPotentialTriangleHessian(const Vertices& V, const Triangles& F, Eigen::Index t, double density,
                                         const Vec3& gravity, const Vec3& origin, std::array<Eigen::Matrix3d, 9>& H) {
    const double g = gravity.norm();
    for (auto& b : H) b.setZero();
    if (density == 0.0 || g == 0.0) return;
    const Vec3 u = -gravity / g;
    const double c = density * g / 24.0;
    const Vec3 p[3] = {V.row(F(t, 0)).transpose() - origin, V.row(F(t, 1)).transpose() - origin,
                       V.row(F(t, 2)).transpose() - origin};
    const double h[3] = {u.dot(p[0]), u.dot(p[1]), u.dot(p[2])};
    const double uN = u.dot((p[1] - p[0]).cross(p[2] - p[0]));
    const double S = h[0] * h[0] + h[1] * h[1] + h[2] * h[2] + h[0] * h[1] + h[1] * h[2] + h[2] * h[0];
    Vec3 gN[3], gS[3];
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        gN[i] = (p[j] - p[k]).cross(u);
        gS[i] = (2 * h[i] + h[j] + h[k]) * u;
    }
    const Eigen::Matrix3d uu = u * u.transpose(), U = skew(u);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            // d2(u.N)/dx_i dx_j: 0 on the diagonal; d/dx_{i+1} of (x_{i+1} - x_{i+2}) x u = -[u]x, of x_{i+2}: +[u]x
            Eigen::Matrix3d dN = Eigen::Matrix3d::Zero();
            if (j == (i + 1) % 3) dN = -U;
            else if (j == (i + 2) % 3) dN = U;
            const Eigen::Matrix3d dS = (i == j ? 2.0 : 1.0) * uu;
            H[size_t(3 * i + j)] = c * (gN[i] * gS[j].transpose() + gS[i] * gN[j].transpose() + S * dN + uN * dS);
        }
}

}  // namespace planner::physics

#include "planner/physics/bending.h"

#include <algorithm>
#include <map>

namespace planner::physics {
namespace {

// cot of the angle between a and b, limited to that of a 1° angle: a scan's sliver (a remeshed
// zone keeps the scan's own at its open border; 2.5e-6° was seen) would otherwise give a hinge a
// stiffness ~1e14 times its neighbours' and stall Newton (860-1063 steps into the time limit on
// the shared head's face-only temple; 9 steps with the limit). Hinges of triangles with all
// angles above 1° are unchanged.
constexpr double kMaxCotangent = 57.28996163075943;  // cot(1°)
double cotangent(const Vec3& a, const Vec3& b) {
    const double s = a.cross(b).norm();
    if (!(s > 1e-300)) return 0.0;
    return std::clamp(a.dot(b) / s, -kMaxCotangent, kMaxCotangent);
}

}  // namespace

std::vector<BendingHinge> bendingHinges(const Vertices& X, const Triangles& F) {
    // edge (min, max) -> the triangles on it, with the vertex opposite
    std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> around;
    for (Eigen::Index t = 0; t < F.rows(); ++t)
        for (int c = 0; c < 3; ++c) {
            const int a = F(t, c), b = F(t, (c + 1) % 3), o = F(t, (c + 2) % 3);
            around[{std::min(a, b), std::max(a, b)}].push_back({int(t), o});
        }
    auto area = [&](Eigen::Index t) {
        const Vec3 p = X.row(F(t, 0)), q = X.row(F(t, 1)), r = X.row(F(t, 2));
        return 0.5 * (q - p).cross(r - p).norm();
    };
    std::vector<BendingHinge> hinges;
    for (const auto& [edge, tris] : around) {
        if (tris.size() != 2) continue;
        const double A0 = area(tris[0].first), A1 = area(tris[1].first);
        if (!(A0 > 0.0) || !(A1 > 0.0)) continue;
        BendingHinge h;
        h.v = {edge.first, edge.second, tris[0].second, tris[1].second};
        const Vec3 x0 = X.row(h.v[0]), x1 = X.row(h.v[1]), x2 = X.row(h.v[2]), x3 = X.row(h.v[3]);
        const Vec3 e0 = x1 - x0, e1 = x2 - x0, e2 = x3 - x0, e3 = x2 - x1, e4 = x3 - x1;
        const double c01 = cotangent(e0, e1), c02 = cotangent(e0, e2);
        const double c03 = cotangent(-e0, e3), c04 = cotangent(-e0, e4);
        h.k = {c03 + c04, c01 + c02, -c01 - c03, -c02 - c04};
        // Bergou's 3 / (A0 + A1) over 3: then the sum converges to the plate's int |Laplace u|^2
        // (measured on a clamped bump over a flat disc, 7..40 rings: 0.75 x 0.745, 0.826, 0.885,
        // 0.906 with 3 / (4 (A0 + A1)); the deficit ~ 1/rings is the rim's missing half-hinges).
        // (floored at the area of two 1° triangles on the hinge edge, for the same reason)
        h.weight = 1.0 / std::max(A0 + A1, e0.squaredNorm() / kMaxCotangent);
        hinges.push_back(h);
    }
    return hinges;
}

double bendingEnergy(const std::vector<BendingHinge>& hinges, const Vertices& X, const Vertices& x, double D,
                     Vertices* grad) {
    double e = 0.0;
    for (const auto& h : hinges) {
        Vec3 s = Vec3::Zero();
        for (int j = 0; j < 4; ++j) s += h.k[size_t(j)] * (x.row(h.v[size_t(j)]) - X.row(h.v[size_t(j)])).transpose();
        e += 0.5 * D * h.weight * s.squaredNorm();
        if (grad)
            for (int j = 0; j < 4; ++j) grad->row(h.v[size_t(j)]) += (D * h.weight * h.k[size_t(j)]) * s.transpose();
    }
    return e;
}

}  // namespace planner::physics

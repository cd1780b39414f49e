#include "planner/physics/hydrostatic.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace planner::physics {

UpwardRayCaster::UpwardRayCaster(const Vertices& V, const Triangles& F, const Vec3& up) : V_(V), F_(F) {
    up_ = up.normalized();
    e1_ = (std::abs(up_.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(up_).normalized();
    e2_ = up_.cross(e1_);
    const Eigen::Index nf = F.rows();
    if (nf == 0 || V.rows() == 0) return;
    double maxU = -std::numeric_limits<double>::infinity(), maxV = maxU;
    minU_ = minV_ = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < V.rows(); ++i) {
        const Vec3 p = V.row(i);
        const double u = p.dot(e1_), v = p.dot(e2_);
        minU_ = std::min(minU_, u), maxU = std::max(maxU, u);
        minV_ = std::min(minV_, v), maxV = std::max(maxV, v);
    }
    const double extent = std::max({maxU - minU_, maxV - minV_, 1e-12});
    const int side = std::max(1, int(std::sqrt(double(nf)) * 0.7));
    cell_ = extent / side * 1.0000001;
    nu_ = std::max(1, int((maxU - minU_) / cell_) + 1);
    nv_ = std::max(1, int((maxV - minV_) / cell_) + 1);
    auto cellRange = [&](Eigen::Index t, int& u0, int& u1, int& v0, int& v1) {
        double a = 1e300, b = -1e300, c = 1e300, d = -1e300;
        for (int k = 0; k < 3; ++k) {
            const Vec3 p = V.row(F(t, k));
            a = std::min(a, p.dot(e1_)), b = std::max(b, p.dot(e1_));
            c = std::min(c, p.dot(e2_)), d = std::max(d, p.dot(e2_));
        }
        u0 = std::clamp(int((a - minU_) / cell_), 0, nu_ - 1), u1 = std::clamp(int((b - minU_) / cell_), 0, nu_ - 1);
        v0 = std::clamp(int((c - minV_) / cell_), 0, nv_ - 1), v1 = std::clamp(int((d - minV_) / cell_), 0, nv_ - 1);
    };
    std::vector<int> count(size_t(nu_) * nv_ + 1, 0);
    int u0, u1, v0, v1;
    for (Eigen::Index t = 0; t < nf; ++t) {
        cellRange(t, u0, u1, v0, v1);
        for (int v = v0; v <= v1; ++v)
            for (int u = u0; u <= u1; ++u) ++count[size_t(v) * nu_ + u + 1];
    }
    for (size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
    cellStart_ = count;
    cellTris_.assign(size_t(count.back()), 0);
    for (Eigen::Index t = 0; t < nf; ++t) {
        cellRange(t, u0, u1, v0, v1);
        for (int v = v0; v <= v1; ++v)
            for (int u = u0; u <= u1; ++u) cellTris_[size_t(count[size_t(v) * nu_ + u]++)] = int(t);
    }
}

double UpwardRayCaster::columnHeight(int vertex) const {
    if (cellTris_.empty()) return 0.0;
    const Vec3 o = V_.row(vertex);
    const int u = std::clamp(int((o.dot(e1_) - minU_) / cell_), 0, nu_ - 1);
    const int v = std::clamp(int((o.dot(e2_) - minV_) / cell_), 0, nv_ - 1);
    const size_t c = size_t(v) * nu_ + u;
    double best = std::numeric_limits<double>::infinity();
    bool bestLeaves = false;
    for (int k = cellStart_[c]; k < cellStart_[c + 1]; ++k) {
        const int t = cellTris_[size_t(k)];
        const int a = F_(t, 0), b = F_(t, 1), d = F_(t, 2);
        if (a == vertex || b == vertex || d == vertex) continue;
        // Moeller-Trumbore with the ray direction up_.
        const Vec3 p0 = V_.row(a), e1 = Vec3(V_.row(b)) - p0, e2 = Vec3(V_.row(d)) - p0;
        const Vec3 h = up_.cross(e2);
        const double det = e1.dot(h);
        if (std::abs(det) < 1e-30) continue;
        const double inv = 1.0 / det;
        const Vec3 s = o - p0;
        const double bu = s.dot(h) * inv;
        if (bu < 0.0 || bu > 1.0) continue;
        const Vec3 q = s.cross(e1);
        const double bv = up_.dot(q) * inv;
        if (bv < 0.0 || bu + bv > 1.0) continue;
        const double tt = e2.dot(q) * inv;
        if (tt > 1e-12 && tt < best) {
            best = tt;
            bestLeaves = e1.cross(e2).dot(up_) > 0.0;  // outward normal points up: leaving the fluid
        }
    }
    return (std::isfinite(best) && bestLeaves) ? best : 0.0;
}

void hydrostaticForces(const Vertices& V, const Triangles& F, const Eigen::VectorXd& areas, double density,
                       const Vec3& gravity, Vertices& forces) {
    forces.setZero(V.rows(), 3);
    const double g = gravity.norm();
    if (density == 0.0 || g == 0.0) return;
    const Vec3 down = gravity / g;
    UpwardRayCaster caster(V, F, -down);
    for (Eigen::Index i = 0; i < V.rows(); ++i) {
        const double h = caster.columnHeight(int(i));
        if (h > 0.0) forces.row(i) = (density * g * h * areas(i)) * down.transpose();
    }
}

}  // namespace planner::physics

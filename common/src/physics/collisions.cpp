#include "planner/physics/collisions.h"

#include <algorithm>

namespace planner::physics {

size_t HashGrid::hashCell(long long i, long long j, long long k) const {
    const unsigned long long h = (unsigned long long)(i * 73856093LL) ^ (unsigned long long)(j * 19349663LL) ^
                                 (unsigned long long)(k * 83492791LL);
    return size_t(h % tableSize_);
}

void HashGrid::build(const Vertices& P, double cellSize) {
    cell_ = cellSize;
    const size_t n = size_t(P.rows());
    tableSize_ = std::max<size_t>(1, 2 * n);
    start_.assign(tableSize_ + 1, 0);
    std::vector<size_t> bucket(n);
    for (size_t p = 0; p < n; ++p) {
        bucket[p] = hashCell((long long)std::floor(P(Eigen::Index(p), 0) / cell_),
                             (long long)std::floor(P(Eigen::Index(p), 1) / cell_),
                             (long long)std::floor(P(Eigen::Index(p), 2) / cell_));
        ++start_[bucket[p] + 1];
    }
    for (size_t b = 1; b <= tableSize_; ++b) start_[b] += start_[b - 1];
    entries_.assign(n, 0);
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (size_t p = 0; p < n; ++p) entries_[size_t(fill[bucket[p]]++)] = int(p);
}

void findParticlePairs(const Vertices& P, double radius, double margin, const HashGrid& grid,
                       std::vector<std::array<int, 2>>& pairs) {
    pairs.clear();
    const double reach = 2.0 * radius + margin;
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
        const Vec3 p = P.row(i);
        grid.forEachInBox(p - Vec3::Constant(reach), p + Vec3::Constant(reach), [&](int j) {
            if (j > i && (P.row(j).transpose() - p).squaredNorm() < reach * reach) pairs.push_back({int(i), j});
        });
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
}

void findParticleTriangles(const Vertices& P, double radius, double margin, const HashGrid& grid,
                           const Vertices& X, const Triangles& F, int meshIndex,
                           std::vector<std::array<int, 3>>& out) {
    const double reach = radius + margin;
    const size_t first = out.size();
    for (Eigen::Index t = 0; t < F.rows(); ++t) {
        const Vec3 a = X.row(F(t, 0)), b = X.row(F(t, 1)), c = X.row(F(t, 2));
        const Vec3 lo = a.cwiseMin(b).cwiseMin(c) - Vec3::Constant(reach);
        const Vec3 hi = a.cwiseMax(b).cwiseMax(c) + Vec3::Constant(reach);
        grid.forEachInBox(lo, hi, [&](int p) {
            const Vec3 q = P.row(p);
            if ((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all())
                out.push_back({p, meshIndex, int(t)});
        });
    }
    std::sort(out.begin() + std::ptrdiff_t(first), out.end());
    out.erase(std::unique(out.begin() + std::ptrdiff_t(first), out.end()), out.end());
}

bool projectParticleParticle(const Vec3& p1, const Vec3& p2, double w1, double w2, double minDistance, Vec3& dp1,
                             Vec3& dp2) {
    dp1.setZero();
    dp2.setZero();
    const Vec3 d = p1 - p2;
    const double len = d.norm();
    if (len >= minDistance || len < 1e-14 || w1 + w2 <= 0.0) return false;
    const Vec3 n = d / len;
    const double s = (minDistance - len) / (w1 + w2);
    dp1 = (s * w1) * n;
    dp2 = (-s * w2) * n;
    return true;
}

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, Vec3& bary) {
    // Ericson, Real-Time Collision Detection, 5.1.5.
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return bary = Vec3(1, 0, 0), a;
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return bary = Vec3(0, 1, 0), b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const double v = d1 / (d1 - d3);
        return bary = Vec3(1 - v, v, 0), a + v * ab;
    }
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return bary = Vec3(0, 0, 1), c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const double w = d2 / (d2 - d6);
        return bary = Vec3(1 - w, 0, w), a + w * ac;
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return bary = Vec3(0, 1 - w, w), b + w * (c - b);
    }
    const double denom = va + vb + vc;
    if (!(std::abs(denom) > 0.0)) return bary = Vec3(1, 0, 0), a;  // zero-area triangle
    const double v = vb / denom, w = vc / denom;
    return bary = Vec3(1 - v - w, v, w), a + v * ab + w * ac;
}

bool projectParticleTriangle(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c, double wq,
                             const Vec3& wabc, double radius, Vec3& dq, Vec3& da, Vec3& db, Vec3& dc) {
    dq.setZero(), da.setZero(), db.setZero(), dc.setZero();
    Vec3 bary;
    const Vec3 s = closestPointOnTriangle(q, a, b, c, bary);
    Vec3 d = q - s;
    double len = d.norm();
    if (len >= radius) return false;
    Vec3 n;
    if (len > 1e-12) {
        n = d / len;
    } else {
        n = (b - a).cross(c - a);
        const double nn = n.norm();
        if (nn < 1e-30) return false;  // degenerate triangle and particle on it: no direction
        n /= nn;
        len = 0.0;
    }
    // C = n.(q - sum bary_k x_k) - r; grad_q = n, grad_k = -bary_k n.
    const double C = len - radius;
    const double wsum = wq + bary.cwiseProduct(bary).dot(wabc);
    if (wsum <= 0.0) return false;
    const double s0 = -C / wsum;
    dq = (s0 * wq) * n;
    da = (-s0 * wabc(0) * bary(0)) * n;
    db = (-s0 * wabc(1) * bary(1)) * n;
    dc = (-s0 * wabc(2) * bary(2)) * n;
    return true;
}

}  // namespace planner::physics

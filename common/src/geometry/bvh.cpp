#include "planner/geometry/bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "closest_point_on_triangle.h"

namespace planner::geometry {

namespace {
constexpr int kLeafSize = 4;

double boxDistanceSquared(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Vec3& p) {
    const Eigen::Vector3d d = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
    return d.squaredNorm();
}

// Slab test; returns whether [tMin, tMax] meets the box.
bool rayHitsBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Vec3& o, const Vec3& invDir,
                double tMin, double tMax) {
    for (int k = 0; k < 3; ++k) {
        double t0 = (lo(k) - o(k)) * invDir(k), t1 = (hi(k) - o(k)) * invDir(k);
        if (std::isnan(t0) || std::isnan(t1)) {  // origin on the slab plane with a zero direction
            if (o(k) < lo(k) || o(k) > hi(k)) return false;
            continue;
        }
        if (t0 > t1) std::swap(t0, t1);
        tMin = std::max(tMin, t0);
        tMax = std::min(tMax, t1);
        if (tMin > tMax) return false;
    }
    return true;
}

// Möller–Trumbore, both faces; fills barycentric and t.
bool rayTriangle(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c, double& t, Vec3& bary) {
    const Vec3 e1 = b - a, e2 = c - a;
    const Vec3 p = d.cross(e2);
    const double det = e1.dot(p);
    const double scale = e1.norm() * e2.norm() * d.norm();
    if (std::abs(det) <= 1e-14 * scale) return false;
    const double inv = 1.0 / det;
    const Vec3 s = o - a;
    const double u = s.dot(p) * inv;
    if (u < 0.0 || u > 1.0) return false;
    const Vec3 q = s.cross(e1);
    const double v = d.dot(q) * inv;
    if (v < 0.0 || u + v > 1.0) return false;
    t = e2.dot(q) * inv;
    bary = Vec3(1 - u - v, u, v);
    return true;
}
}  // namespace

TriangleBvh::TriangleBvh(const TriMesh& mesh) : mesh_(mesh) {
    const int n = static_cast<int>(mesh_.F.rows());
    if (n == 0) return;
    std::vector<Eigen::Vector3d> centroids(static_cast<size_t>(n));
    for (int t = 0; t < n; ++t)
        centroids[static_cast<size_t>(t)] =
            (mesh_.V.row(mesh_.F(t, 0)) + mesh_.V.row(mesh_.F(t, 1)) + mesh_.V.row(mesh_.F(t, 2))).transpose() / 3.0;
    order_.resize(static_cast<size_t>(n));
    std::iota(order_.begin(), order_.end(), 0);
    nodes_.reserve(static_cast<size_t>(2 * n / kLeafSize + 2));
    build(0, n, centroids);
}

int TriangleBvh::build(int begin, int end, const std::vector<Eigen::Vector3d>& centroids) {
    const int index = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    Eigen::Vector3d clo = lo, chi = hi;
    for (int i = begin; i < end; ++i) {
        const int t = order_[static_cast<size_t>(i)];
        for (int k = 0; k < 3; ++k) {
            const Eigen::Vector3d v = mesh_.V.row(mesh_.F(t, k)).transpose();
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
        clo = clo.cwiseMin(centroids[static_cast<size_t>(t)]);
        chi = chi.cwiseMax(centroids[static_cast<size_t>(t)]);
    }
    nodes_[static_cast<size_t>(index)].lo = lo;
    nodes_[static_cast<size_t>(index)].hi = hi;
    if (end - begin <= kLeafSize) {
        nodes_[static_cast<size_t>(index)].begin = begin;
        nodes_[static_cast<size_t>(index)].end = end;
        return index;
    }
    int axis = 0;
    (chi - clo).maxCoeff(&axis);
    const int mid = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end, [&](int a, int b) {
        return centroids[static_cast<size_t>(a)](axis) < centroids[static_cast<size_t>(b)](axis);
    });
    const int left = build(begin, mid, centroids);
    const int right = build(mid, end, centroids);
    nodes_[static_cast<size_t>(index)].left = left;
    nodes_[static_cast<size_t>(index)].right = right;
    return index;
}

ClosestPoint TriangleBvh::closestPoint(const Vec3& query) const {
    ClosestPoint best;
    if (nodes_.empty()) return best;
    double bestD2 = std::numeric_limits<double>::infinity();
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[static_cast<size_t>(stack[--top])];
        if (boxDistanceSquared(node.lo, node.hi, query) >= bestD2) continue;
        if (node.left < 0) {
            for (int i = node.begin; i < node.end; ++i) {
                const int t = order_[static_cast<size_t>(i)];
                const Vec3 a = mesh_.V.row(mesh_.F(t, 0)), b = mesh_.V.row(mesh_.F(t, 1)),
                           c = mesh_.V.row(mesh_.F(t, 2));
                const Vec3 w = detail::closestPointBarycentric(query, a, b, c);
                const Vec3 p = w(0) * a + w(1) * b + w(2) * c;
                const double d2 = (p - query).squaredNorm();
                if (d2 < bestD2) {
                    bestD2 = d2;
                    best.point.triangle = t;
                    best.point.barycentric = w;
                    best.point.position = p;
                }
            }
            continue;
        }
        // Visit the nearer child first (pushed last).
        const Node& l = nodes_[static_cast<size_t>(node.left)];
        const Node& r = nodes_[static_cast<size_t>(node.right)];
        const double dl = boxDistanceSquared(l.lo, l.hi, query), dr = boxDistanceSquared(r.lo, r.hi, query);
        if (dl < dr) {
            stack[top++] = node.right;
            stack[top++] = node.left;
        } else {
            stack[top++] = node.left;
            stack[top++] = node.right;
        }
    }
    best.distance = std::sqrt(bestD2);
    return best;
}

template <class OnHit>
void TriangleBvh::visitRayHits(const Vec3& origin, const Vec3& direction, double tMin, double& tMax, OnHit&& hit) const {
    if (nodes_.empty()) return;
    const Vec3 invDir = direction.cwiseInverse();
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[static_cast<size_t>(stack[--top])];
        if (!rayHitsBox(node.lo, node.hi, origin, invDir, tMin, tMax)) continue;
        if (node.left >= 0) {
            stack[top++] = node.left;
            stack[top++] = node.right;
            continue;
        }
        for (int i = node.begin; i < node.end; ++i) {
            const int t = order_[static_cast<size_t>(i)];
            const Vec3 a = mesh_.V.row(mesh_.F(t, 0)), b = mesh_.V.row(mesh_.F(t, 1)), c = mesh_.V.row(mesh_.F(t, 2));
            double s = 0;
            Vec3 w;
            if (rayTriangle(origin, direction, a, b, c, s, w) && s >= tMin && s <= tMax) {
                RayHit h;
                h.t = s;
                h.point.triangle = t;
                h.point.barycentric = w;
                h.point.position = w(0) * a + w(1) * b + w(2) * c;
                hit(h);
            }
        }
    }
}

bool TriangleBvh::rayCast(const Vec3& origin, const Vec3& direction, RayHit& hit, double tMin, double tMax) const {
    bool found = false;
    visitRayHits(origin, direction, tMin, tMax, [&](const RayHit& h) {
        hit = h;
        tMax = h.t;  // only nearer hits from now on
        found = true;
    });
    return found;
}

std::vector<RayHit> TriangleBvh::rayCastAll(const Vec3& origin, const Vec3& direction, double tMin, double tMax) const {
    std::vector<RayHit> hits;
    visitRayHits(origin, direction, tMin, tMax, [&](const RayHit& h) { hits.push_back(h); });
    std::sort(hits.begin(), hits.end(), [](const RayHit& x, const RayHit& y) { return x.t < y.t; });
    return hits;
}

}  // namespace planner::geometry

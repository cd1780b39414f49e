#pragma once
// Private to the geometry sources.
#include <algorithm>

#include "planner/mesh.h"

namespace planner::geometry::detail {

// Closest point to p on triangle (a, b, c) (Ericson, Real-Time Collision Detection §5.1.5),
// as barycentric weights of a, b, c. Handles degenerate triangles.
inline Vec3 closestPointBarycentric(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const double v = d1 / (d1 - d3);
        return {1 - v, v, 0};
    }
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const double w = d2 / (d2 - d6);
        return {1 - w, 0, w};
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {0, 1 - w, w};
    }
    const double denom = va + vb + vc;
    if (!(denom > 0)) {  // degenerate (collinear) triangle: best of the three edges
        auto seg = [&](const Vec3& s, const Vec3& e) {
            const Vec3 d = e - s;
            const double len2 = d.squaredNorm();
            const double t = len2 > 0 ? std::clamp((p - s).dot(d) / len2, 0.0, 1.0) : 0.0;
            return t;
        };
        const double t0 = seg(a, b), t1 = seg(b, c), t2 = seg(c, a);
        const Vec3 w0(1 - t0, t0, 0), w1(0, 1 - t1, t1), w2(t2, 0, 1 - t2);
        auto dist = [&](const Vec3& w) { return (w(0) * a + w(1) * b + w(2) * c - p).squaredNorm(); };
        const double e0 = dist(w0), e1 = dist(w1), e2 = dist(w2);
        return e0 <= e1 && e0 <= e2 ? w0 : (e1 <= e2 ? w1 : w2);
    }
    const double v = vb / denom, w = vc / denom;
    return {1 - v - w, v, w};
}

}  // namespace planner::geometry::detail

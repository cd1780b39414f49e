#include "planner/geometry/outline_curve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_set>

#include "closest_point_on_triangle.h"
#include "planner/geometry/adjacency.h"

namespace planner::geometry {

namespace {
// Barry and Goldman's pyramid for the segment p1 -> p2 at parameter s in [0, 1], with knots
// spaced by the square roots of the chords (centripetal).
Vec3 catmullRomPoint(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3, double s) {
    auto knot = [](const Vec3& a, const Vec3& b) { return std::max(std::sqrt((b - a).norm()), 1e-12); };
    const double t0 = 0.0, t1 = t0 + knot(p0, p1), t2 = t1 + knot(p1, p2), t3 = t2 + knot(p2, p3);
    const double t = t1 + s * (t2 - t1);
    const Vec3 a1 = ((t1 - t) * p0 + (t - t0) * p1) / (t1 - t0);
    const Vec3 a2 = ((t2 - t) * p1 + (t - t1) * p2) / (t2 - t1);
    const Vec3 a3 = ((t3 - t) * p2 + (t - t2) * p3) / (t3 - t2);
    const Vec3 b1 = ((t2 - t) * a1 + (t - t0) * a2) / (t2 - t0);
    const Vec3 b2 = ((t3 - t) * a2 + (t - t1) * a3) / (t3 - t1);
    return ((t2 - t) * b1 + (t - t1) * b2) / (t2 - t1);
}
}  // namespace

std::vector<Vec3> closedCatmullRom(const std::vector<Vec3>& controls, double spacing, std::vector<int>* segmentOf) {
    const size_t n = controls.size();
    if (n < 3) throw std::invalid_argument("closedCatmullRom: at least 3 control points");
    if (!(spacing > 0) || !std::isfinite(spacing)) throw std::invalid_argument("closedCatmullRom: spacing must be positive");
    std::vector<Vec3> out;
    if (segmentOf) segmentOf->clear();
    for (size_t i = 0; i < n; ++i) {
        const Vec3& p0 = controls[(i + n - 1) % n];
        const Vec3& p1 = controls[i];
        const Vec3& p2 = controls[(i + 1) % n];
        const Vec3& p3 = controls[(i + 2) % n];
        const int samples = std::max(1, static_cast<int>(std::ceil((p2 - p1).norm() / spacing)));
        for (int k = 0; k < samples; ++k) {
            out.push_back(k == 0 ? p1 : catmullRomPoint(p0, p1, p2, p3, static_cast<double>(k) / samples));
            if (segmentOf) segmentOf->push_back(static_cast<int>(i));
        }
    }
    return out;
}

namespace {
// The point of the surface closest to `target` among the triangles within `radius` of `from`
// (reached from `from`'s triangle through shared vertices): a projection that moves along the
// surface at most `radius` per call, so a projected curve stays continuous and never jumps to
// another sheet of a fold, as a global closest point can when the spline runs inside a bulge
// or above a hollow.
SurfacePoint trackedProjection(const TriMesh& mesh, const std::vector<std::vector<int>>& vertexTriangles,
                               const SurfacePoint& from, const Vec3& target, double radius) {
    SurfacePoint best = from;
    double bestDistance = (from.position - target).norm();
    std::unordered_set<int> seen{from.triangle};
    std::vector<int> stack{from.triangle};
    while (!stack.empty()) {
        const int t = stack.back();
        stack.pop_back();
        const Vec3 a = mesh.V.row(mesh.F(t, 0)), b = mesh.V.row(mesh.F(t, 1)), c = mesh.V.row(mesh.F(t, 2));
        const Vec3 w = detail::closestPointBarycentric(target, a, b, c);
        const Vec3 q = w(0) * a + w(1) * b + w(2) * c;
        if ((q - target).norm() < bestDistance) {
            bestDistance = (q - target).norm();
            best = {t, w, q};
        }
        const Vec3 near = detail::closestPointBarycentric(from.position, a, b, c);
        if ((near(0) * a + near(1) * b + near(2) * c - from.position).norm() > radius) continue;
        for (int k = 0; k < 3; ++k)
            for (int n : vertexTriangles[static_cast<size_t>(mesh.F(t, k))])
                if (seen.insert(n).second) stack.push_back(n);
    }
    return best;
}
}  // namespace

std::vector<OutlinePoint> smoothOutline(const TriangleBvh& bvh, const std::vector<SurfacePoint>& markers,
                                        double spacing) {
    std::vector<Vec3> controls;
    controls.reserve(markers.size());
    for (const auto& m : markers) controls.push_back(m.position);
    std::vector<int> segmentOf;
    const std::vector<Vec3> curve = closedCatmullRom(controls, spacing, &segmentOf);
    const TriMesh& mesh = bvh.mesh();
    const auto triangles = vertexTriangles(mesh);
    std::vector<OutlinePoint> out;
    out.reserve(curve.size());
    for (size_t k = 0; k < curve.size(); ++k) {
        OutlinePoint p;
        p.segment = segmentOf[k];
        if (k == 0 || segmentOf[k - 1] != segmentOf[k]) {
            p.point = markers[static_cast<size_t>(segmentOf[k])];  // a marker is a sample and on the surface
        } else {
            const double step = (curve[k] - curve[k - 1]).norm();
            p.point = trackedProjection(mesh, triangles, out.back().point, curve[k], 2.0 * step);
            p.marker = false;
        }
        out.push_back(p);
    }
    return out;
}

std::vector<OutlinePoint> smoothOutlineAlong(const TriangleBvh& bvh, const std::vector<SurfacePoint>& markers,
                                             const std::vector<std::vector<Vec3>>& paths, double spacing) {
    const size_t n = markers.size();
    if (paths.size() != n) throw std::invalid_argument("smoothOutlineAlong: one path per marker segment");
    const TriMesh& mesh = bvh.mesh();
    const auto triangles = vertexTriangles(mesh);
    std::vector<OutlinePoint> out;
    for (size_t i = 0; i < n; ++i) {
        const Vec3& p0 = markers[(i + n - 1) % n].position;
        const Vec3& p1 = markers[i].position;
        const Vec3& p2 = markers[(i + 1) % n].position;
        const Vec3& p3 = markers[(i + 2) % n].position;
        const auto& path = paths[i];
        std::vector<double> along{0.0};
        for (size_t k = 1; k < path.size(); ++k) along.push_back(along.back() + (path[k] - path[k - 1]).norm());
        const double length = along.back();
        const int samples = std::max(1, static_cast<int>(std::ceil(length / spacing)));
        out.push_back({markers[i], static_cast<int>(i)});
        size_t piece = 0;
        for (int k = 1; k < samples; ++k) {
            const double s = static_cast<double>(k) / samples;
            while (piece + 2 < along.size() && along[piece + 1] < s * length) ++piece;
            const double span = along[piece + 1] - along[piece];
            const double f = span > 0 ? std::clamp((s * length - along[piece]) / span, 0.0, 1.0) : 0.0;
            const Vec3 base = (1 - f) * path[piece] + f * path[piece + 1];
            const Vec3 offset = catmullRomPoint(p0, p1, p2, p3, s) - ((1 - s) * p1 + s * p2);
            const SurfacePoint start = bvh.closestPoint(base).point;
            out.push_back({trackedProjection(mesh, triangles, start, base + offset, 2.0 * offset.norm() + spacing),
                           static_cast<int>(i), false});
        }
    }
    return out;
}

}  // namespace planner::geometry

#include "planner/geometry/outline_curve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

std::vector<OutlinePoint> smoothOutline(const TriangleBvh& bvh, const std::vector<SurfacePoint>& markers,
                                        double spacing) {
    std::vector<Vec3> controls;
    controls.reserve(markers.size());
    for (const auto& m : markers) controls.push_back(m.position);
    std::vector<int> segmentOf;
    const std::vector<Vec3> curve = closedCatmullRom(controls, spacing, &segmentOf);
    std::vector<OutlinePoint> out;
    out.reserve(curve.size());
    size_t nextMarker = 0;
    for (size_t k = 0; k < curve.size(); ++k) {
        OutlinePoint p;
        p.segment = segmentOf[k];
        const bool isMarker = nextMarker < markers.size() && segmentOf[k] == static_cast<int>(nextMarker) &&
                              (k == 0 || segmentOf[k - 1] != segmentOf[k]);
        if (isMarker) {
            p.point = markers[nextMarker++];
        } else {
            p.point = bvh.closestPoint(curve[k]).point;
        }
        out.push_back(p);
    }
    return out;
}

}  // namespace planner::geometry

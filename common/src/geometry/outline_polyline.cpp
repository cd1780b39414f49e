#include "outline_polyline.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace planner::geometry::detail {

double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 d = b - a;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    return (a + t * d - p).norm();
}

OutlinePolyline::OutlinePolyline(std::vector<Vec3> points) : points_(std::move(points)) {
    cumulative_.assign(points_.size() + 1, 0.0);
    for (size_t i = 0; i < points_.size(); ++i)
        cumulative_[i + 1] = cumulative_[i] + (points_[(i + 1) % points_.size()] - points_[i]).norm();
    length_ = cumulative_.back();
    // Bounding spheres of runs of kBlock segments, to skip most of them in distance().
    for (size_t b = 0; b * kBlock < points_.size(); ++b) {
        const size_t end = std::min(points_.size(), (b + 1) * kBlock);
        Vec3 centre = Vec3::Zero();
        for (size_t i = b * kBlock; i <= end; ++i) centre += points_[i % points_.size()];
        centre /= static_cast<double>(end - b * kBlock + 1);
        double radius = 0;
        for (size_t i = b * kBlock; i <= end; ++i) radius = std::max(radius, (points_[i % points_.size()] - centre).norm());
        blockCentre_.push_back(centre);
        blockRadius_.push_back(radius);
    }
}

Vec3 OutlinePolyline::at(double s) const {
    if (points_.empty()) return Vec3::Zero();
    s = std::fmod(s, length_);
    if (s < 0) s += length_;
    const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
    const size_t i = std::min(static_cast<size_t>(std::max<std::ptrdiff_t>(it - cumulative_.begin() - 1, 0)),
                              points_.size() - 1);
    const double seg = cumulative_[i + 1] - cumulative_[i];
    const double t = seg > 0 ? (s - cumulative_[i]) / seg : 0.0;
    return (1 - t) * points_[i] + t * points_[(i + 1) % points_.size()];
}

double OutlinePolyline::forward(double s0, double s1) const {
    double d = std::fmod(s1 - s0, length_);
    if (d < 0) d += length_;
    return d;
}

double OutlinePolyline::chordDeviation(double s0, double s1) const {
    const Vec3 a = at(s0), b = at(s1);
    const double span = forward(s0, s1);
    double s = std::fmod(s0, length_);
    if (s < 0) s += length_;
    auto i = static_cast<size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), s) - cumulative_.begin());
    double worst = 0.0;
    const size_t n = points_.size();
    for (size_t step = 0; step < n; ++step, ++i) {
        const size_t k = i % n;
        const double along = forward(s0, cumulative_[k]);
        if (along <= 0 || along >= span) break;
        worst = std::max(worst, segmentDistance(points_[k], a, b));
    }
    return worst;
}

double OutlinePolyline::distance(const Vec3& p, double upperBound) const {
    double best = upperBound;
    const size_t n = points_.size();
    for (size_t b = 0; b < blockCentre_.size(); ++b) {
        if ((p - blockCentre_[b]).norm() - blockRadius_[b] >= best) continue;  // no closer segment in it
        for (size_t i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i)
            best = std::min(best, segmentDistance(p, points_[i], points_[(i + 1) % n]));
    }
    return std::isfinite(best) && best >= upperBound ? distance(p) : best;
}

double OutlinePolyline::turnAngle(int i) const {
    const size_t n = points_.size();
    const auto k = static_cast<size_t>(i);
    const Vec3 in = points_[k] - points_[(k + n - 1) % n], out = points_[(k + 1) % n] - points_[k];
    const double d = in.norm() * out.norm();
    if (!(d > 0)) return 0.0;
    return std::acos(std::clamp(in.dot(out) / d, -1.0, 1.0));
}

}  // namespace planner::geometry::detail

#pragma once
// Private to the geometry sources: a closed polyline parametrised by arc length, for keeping a
// resampled outline on the outline it came from.
#include <limits>
#include <vector>

#include "planner/mesh.h"

namespace planner::geometry::detail {

class OutlinePolyline {
public:
    explicit OutlinePolyline(std::vector<Vec3> points);  // closed: the last point joins the first

    double length() const { return length_; }
    int pointCount() const { return static_cast<int>(points_.size()); }
    double param(int i) const { return cumulative_[static_cast<size_t>(i)]; }
    // The point at arc length s (taken modulo the length).
    Vec3 at(double s) const;
    // Arc length from s0 forwards to s1, in [0, length).
    double forward(double s0, double s1) const;
    // Largest distance of the polyline's points strictly between s0 and s1 (forwards) from the
    // chord at(s0)-at(s1).
    double chordDeviation(double s0, double s1) const;
    // Euclidean distance from p to the polyline. A known upper bound (the distance of a point
    // nearby plus how far it is) lets it skip most segments.
    double distance(const Vec3& p, double upperBound = std::numeric_limits<double>::infinity()) const;
    // The angle the polyline turns by at point i (0 when straight), radians.
    double turnAngle(int i) const;

private:
    std::vector<Vec3> points_;
    std::vector<double> cumulative_;  // #points + 1, arc length at each point (last = length)
    double length_ = 0.0;
    static constexpr size_t kBlock = 16;
    std::vector<Vec3> blockCentre_;  // segments [b kBlock, (b+1) kBlock): a sphere holding them
    std::vector<double> blockRadius_;
};

// Distance from p to the segment a-b.
double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b);

}  // namespace planner::geometry::detail

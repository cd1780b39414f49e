#include "planner/geometry/min_angle.h"

#include <algorithm>

#include "band_mesh.h"

namespace planner::geometry {

double minAngleDegrees(const Vertices& V, const Triangles& F, const std::vector<int>& rows) {
    constexpr double kDegrees = 180.0 / 3.14159265358979323846;
    double worst = 180.0;
    for (int t : rows) {
        const Vec3 a = V.row(F(t, 0)).transpose(), b = V.row(F(t, 1)).transpose(), c = V.row(F(t, 2)).transpose();
        worst = std::min(worst, detail::minAngle(a, b, c) * kDegrees);
    }
    return worst;
}

}  // namespace planner::geometry

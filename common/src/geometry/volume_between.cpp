#include "planner/geometry/volume_between.h"

#include <stdexcept>

namespace planner::geometry {

double volumeBetween(const TriMesh& before, const TriMesh& after) {
    if (before.V.rows() != after.V.rows() || before.F.rows() != after.F.rows() || before.F != after.F)
        throw std::invalid_argument(
            "volumeBetween: the two surfaces must have the same vertices count and the same triangles");
    if (before.V.rows() == 0) return 0.0;
    const Vec3 o = before.V.colwise().mean().transpose();
    double six = 0.0;
    for (Eigen::Index t = 0; t < after.F.rows(); ++t) {
        const Vec3 a1 = after.V.row(after.F(t, 0)).transpose() - o;
        const Vec3 b1 = after.V.row(after.F(t, 1)).transpose() - o;
        const Vec3 c1 = after.V.row(after.F(t, 2)).transpose() - o;
        const Vec3 a0 = before.V.row(before.F(t, 0)).transpose() - o;
        const Vec3 b0 = before.V.row(before.F(t, 1)).transpose() - o;
        const Vec3 c0 = before.V.row(before.F(t, 2)).transpose() - o;
        six += a1.dot(b1.cross(c1)) - a0.dot(b0.cross(c0));  // after, plus before reversed
    }
    return six / 6.0;
}

}  // namespace planner::geometry

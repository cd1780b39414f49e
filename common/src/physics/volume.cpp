#include "planner/physics/volume.h"

namespace planner::physics {

double closedVolume(const Vertices& V, const Triangles& F, const Vec3& origin) {
    double six = 0.0;
    for (Eigen::Index t = 0; t < F.rows(); ++t) {
        const Vec3 a = V.row(F(t, 0)).transpose() - origin;
        const Vec3 b = V.row(F(t, 1)).transpose() - origin;
        const Vec3 c = V.row(F(t, 2)).transpose() - origin;
        six += a.cross(b).dot(c);
    }
    return six / 6.0;
}

double closedVolumeGradient(const Vertices& V, const Triangles& F, Vertices& grad, const Vec3& origin) {
    grad.setZero(V.rows(), 3);
    double six = 0.0;
    for (Eigen::Index t = 0; t < F.rows(); ++t) {
        const int i = F(t, 0), j = F(t, 1), k = F(t, 2);
        const Vec3 a = V.row(i).transpose() - origin;
        const Vec3 b = V.row(j).transpose() - origin;
        const Vec3 c = V.row(k).transpose() - origin;
        const Vec3 bc = b.cross(c);
        six += bc.dot(a);
        grad.row(i) += bc.transpose();
        grad.row(j) += c.cross(a).transpose();
        grad.row(k) += a.cross(b).transpose();
    }
    grad /= 6.0;
    return six / 6.0;
}

}  // namespace planner::physics

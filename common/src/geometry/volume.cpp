#include "planner/geometry/volume.h"

namespace planner::geometry {

double signedVolume(const TriMesh& mesh) {
    if (mesh.V.rows() == 0) return 0.0;
    const Vec3 o = mesh.V.colwise().mean().transpose();
    double six = 0.0;
    for (Eigen::Index t = 0; t < mesh.F.rows(); ++t) {
        const Vec3 a = mesh.V.row(mesh.F(t, 0)).transpose() - o;
        const Vec3 b = mesh.V.row(mesh.F(t, 1)).transpose() - o;
        const Vec3 c = mesh.V.row(mesh.F(t, 2)).transpose() - o;
        six += a.dot(b.cross(c));
    }
    return six / 6.0;
}

}  // namespace planner::geometry

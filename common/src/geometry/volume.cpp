#include "planner/geometry/volume.h"

namespace planner::geometry {

double sixTimesVolumeAbout(const Vertices& V, const Triangles& F, const Vec3& o) {
    double six = 0.0;
    for (Eigen::Index t = 0; t < F.rows(); ++t) {
        const Vec3 a = V.row(F(t, 0)).transpose() - o;
        const Vec3 b = V.row(F(t, 1)).transpose() - o;
        const Vec3 c = V.row(F(t, 2)).transpose() - o;
        six += a.dot(b.cross(c));
    }
    return six;
}

double signedVolume(const TriMesh& mesh) {
    if (mesh.V.rows() == 0) return 0.0;
    return sixTimesVolumeAbout(mesh.V, mesh.F, mesh.V.colwise().mean().transpose()) / 6.0;
}

}  // namespace planner::geometry

#include "planner/geometry/area.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace planner::geometry {

namespace {
double triangleArea(const TriMesh& m, Eigen::Index t) {
    const Vec3 a = m.V.row(m.F(t, 0));
    const Vec3 b = m.V.row(m.F(t, 1));
    const Vec3 c = m.V.row(m.F(t, 2));
    return 0.5 * (b - a).cross(c - a).norm();
}
}  // namespace

double surfaceArea(const TriMesh& mesh) {
    double sum = 0.0;
    for (Eigen::Index t = 0; t < mesh.F.rows(); ++t) sum += triangleArea(mesh, t);
    return sum;
}

Eigen::VectorXd vertexAreas(const Vertices& V, const Triangles& F) {
    Eigen::VectorXd areas = Eigen::VectorXd::Zero(V.rows());
    for (Eigen::Index t = 0; t < F.rows(); ++t) {
        const Vec3 a = V.row(F(t, 0)), b = V.row(F(t, 1)), c = V.row(F(t, 2));
        const double third = 0.5 * (b - a).cross(c - a).norm() / 3.0;
        for (int k = 0; k < 3; ++k) areas(F(t, k)) += third;
    }
    return areas;
}

Eigen::VectorXd vertexMasses(const TriMesh& mesh, double totalMass) {
    if (!std::isfinite(totalMass) || totalMass < 0.0)
        throw std::invalid_argument("vertexMasses: the total mass must be finite and not negative, got " +
                                    std::to_string(totalMass));
    const Eigen::VectorXd areas = vertexAreas(mesh);
    const double total = areas.sum();
    if (!(total > 0.0)) throw std::invalid_argument("vertexMasses: the mesh has no area to share the mass by");
    return areas * (totalMass / total);
}

}  // namespace planner::geometry

#include "planner/physics/vertex_areas.h"

namespace planner::physics {

Eigen::VectorXd vertexAreas(const Vertices& V, const Triangles& F) {
    Eigen::VectorXd A = Eigen::VectorXd::Zero(V.rows());
    for (Eigen::Index t = 0; t < F.rows(); ++t) {
        const Vec3 a = V.row(F(t, 0)), b = V.row(F(t, 1)), c = V.row(F(t, 2));
        const double third = 0.5 * (b - a).cross(c - a).norm() / 3.0;
        for (int k = 0; k < 3; ++k) A(F(t, k)) += third;
    }
    return A;
}

Eigen::VectorXd massesByArea(const Vertices& V, const Triangles& F, double totalMass) {
    Eigen::VectorXd A = vertexAreas(V, F);
    const double sum = A.sum();
    if (!(sum > 0.0)) return Eigen::VectorXd::Constant(V.rows(), V.rows() ? totalMass / double(V.rows()) : 0.0);
    return A * (totalMass / sum);
}

}  // namespace planner::physics

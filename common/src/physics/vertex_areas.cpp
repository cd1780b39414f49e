#include "planner/physics/vertex_areas.h"

namespace planner::physics {

Eigen::VectorXd massesByArea(const Vertices& V, const Triangles& F, double totalMass) {
    Eigen::VectorXd A = vertexAreas(V, F);
    const double sum = A.sum();
    if (!(sum > 0.0)) return Eigen::VectorXd::Constant(V.rows(), V.rows() ? totalMass / double(V.rows()) : 0.0);
    return A * (totalMass / sum);
}

}  // namespace planner::physics

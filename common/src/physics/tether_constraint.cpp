#include "planner/physics/tether_constraint.h"

namespace planner::physics {

bool projectTether(const Vec3& x, const Vec3& a, double maxLength, Vec3& dx) {
    dx.setZero();
    const Vec3 d = x - a;
    const double len = d.norm();
    if (!(len > maxLength) || len < 1e-14) return false;
    dx = -((len - maxLength) / len) * d;
    return true;
}

std::vector<Tether> tethersToFixedVertices(const Vertices& V, const Eigen::VectorXd& invMass, double slack) {
    std::vector<int> fixed;
    for (Eigen::Index i = 0; i < invMass.size(); ++i)
        if (invMass(i) == 0.0) fixed.push_back(int(i));
    std::vector<Tether> tethers;
    tethers.reserve(size_t(invMass.size()) * fixed.size());
    for (Eigen::Index i = 0; i < invMass.size(); ++i) {
        if (invMass(i) == 0.0) continue;
        for (int a : fixed) tethers.push_back({int(i), a, (1.0 + slack) * (V.row(i) - V.row(a)).norm()});
    }
    return tethers;
}

}  // namespace planner::physics

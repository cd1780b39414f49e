#include "planner/physics/membrane_spring_weights.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace planner::physics {

Eigen::VectorXd membraneSpringWeights(const Vertices& V, const Triangles& F, const std::vector<std::array<int, 2>>& edges) {
    const Eigen::Index n = V.rows();
    auto key = [n](int a, int b) { return static_cast<long long>(std::min(a, b)) * n + std::max(a, b); };
    std::unordered_map<long long, size_t> slot;
    slot.reserve(edges.size() * 2);
    for (size_t e = 0; e < edges.size(); ++e) {
        const auto [a, b] = edges[e];
        if (a < 0 || b < 0 || a >= n || b >= n) throw std::invalid_argument("membraneSpringWeights: an edge's vertex is out of range");
        slot.emplace(key(a, b), e);
    }
    Eigen::VectorXd area = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(edges.size()));
    for (Eigen::Index t = 0; t < F.rows(); ++t) {
        for (int k = 0; k < 3; ++k)
            if (F(t, k) < 0 || F(t, k) >= n) throw std::invalid_argument("membraneSpringWeights: a triangle's vertex is out of range");
        const Vec3 a = V.row(F(t, 0)), b = V.row(F(t, 1)), c = V.row(F(t, 2));
        const double A = 0.5 * (b - a).cross(c - a).norm();
        for (int k = 0; k < 3; ++k) {
            const auto it = slot.find(key(F(t, k), F(t, (k + 1) % 3)));
            if (it != slot.end()) area(static_cast<Eigen::Index>(it->second)) += A;
        }
    }
    Eigen::VectorXd w = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(edges.size()));
    const double c = 2.0 / std::sqrt(3.0);
    for (size_t e = 0; e < edges.size(); ++e) {
        const double L2 = (V.row(edges[e][0]) - V.row(edges[e][1])).squaredNorm();
        const double A = area(static_cast<Eigen::Index>(e));
        if (A > 0.0 && L2 > 0.0) w(static_cast<Eigen::Index>(e)) = std::clamp(c * A / L2, 1e-2, 1e2);
    }
    return w;
}

}  // namespace planner::physics

#include "planner/geometry/orientation.h"

#include <map>
#include <utility>

namespace planner::geometry {

int inconsistentEdges(const Triangles& F, std::array<int, 2>* example) {
    // per undirected edge: how many triangles use it, and how many run it from the lower vertex
    std::map<std::pair<int, int>, std::array<int, 2>> uses;
    for (Eigen::Index t = 0; t < F.rows(); ++t)
        for (int k = 0; k < 3; ++k) {
            const int a = F(t, k), b = F(t, (k + 1) % 3);
            auto& u = uses[{std::min(a, b), std::max(a, b)}];
            ++u[0];
            if (a < b) ++u[1];
        }
    int count = 0;
    for (const auto& [edge, u] : uses)
        if (u[0] == 2 && u[1] != 1) {
            if (count == 0 && example != nullptr) *example = {edge.first, edge.second};
            ++count;
        }
    return count;
}

double outwardFlux(const Vertices& V, const Triangles& F) {
    Vec3 centre = Vec3::Zero();
    double area = 0.0;
    for (Eigen::Index t = 0; t < F.rows(); ++t) {
        const Vec3 a = V.row(F(t, 0)), b = V.row(F(t, 1)), c = V.row(F(t, 2));
        const double w = 0.5 * (b - a).cross(c - a).norm();
        centre += w * (a + b + c) / 3.0;
        area += w;
    }
    if (!(area > 0.0)) return 0.0;
    centre /= area;
    double flux = 0.0;
    for (Eigen::Index t = 0; t < F.rows(); ++t) {
        const Vec3 a = V.row(F(t, 0)), b = V.row(F(t, 1)), c = V.row(F(t, 2));
        flux += 0.5 * (b - a).cross(c - a).dot((a + b + c) / 3.0 - centre);
    }
    return flux;
}

}  // namespace planner::geometry

#include "planner/geometry/adjacency.h"

#include <algorithm>

namespace planner::geometry {

std::vector<std::vector<int>> vertexTriangles(const TriMesh& mesh) {
    std::vector<std::vector<int>> vt(static_cast<size_t>(mesh.V.rows()));
    for (Eigen::Index t = 0; t < mesh.F.rows(); ++t)
        for (int k = 0; k < 3; ++k) {
            auto& list = vt[static_cast<size_t>(mesh.F(t, k))];
            if (list.empty() || list.back() != t) list.push_back(static_cast<int>(t));
        }
    return vt;
}

std::vector<std::vector<int>> vertexNeighbours(const TriMesh& mesh) {
    std::vector<std::vector<int>> nb(static_cast<size_t>(mesh.V.rows()));
    for (Eigen::Index t = 0; t < mesh.F.rows(); ++t)
        for (int k = 0; k < 3; ++k) {
            const int a = mesh.F(t, k), b = mesh.F(t, (k + 1) % 3);
            if (a == b) continue;
            nb[static_cast<size_t>(a)].push_back(b);
            nb[static_cast<size_t>(b)].push_back(a);
        }
    for (auto& list : nb) {
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
    }
    return nb;
}

}  // namespace planner::geometry

#include "planner/geometry/edges.h"

#include <algorithm>

namespace planner::geometry {

std::vector<std::array<int, 2>> uniqueEdges(const Triangles& F) {
    std::vector<std::array<int, 2>> edges;
    edges.reserve(static_cast<size_t>(F.rows()) * 3);
    for (Eigen::Index t = 0; t < F.rows(); ++t)
        for (int k = 0; k < 3; ++k) {
            const int a = F(t, k), b = F(t, (k + 1) % 3);
            if (a != b) edges.push_back({std::min(a, b), std::max(a, b)});
        }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    return edges;
}

}  // namespace planner::geometry

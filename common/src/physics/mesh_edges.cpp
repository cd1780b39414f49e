#include "planner/physics/mesh_edges.h"

#include <algorithm>

namespace planner::physics {

std::vector<std::array<int, 2>> uniqueEdges(const Triangles& F) {
    std::vector<std::array<int, 2>> edges;
    edges.reserve(static_cast<size_t>(F.rows()) * 3);
    for (Eigen::Index t = 0; t < F.rows(); ++t)
        for (int c = 0; c < 3; ++c) {
            const int a = F(t, c), b = F(t, (c + 1) % 3);
            if (a == b) continue;  // a collapsed triangle has no edge there
            edges.push_back({std::min(a, b), std::max(a, b)});
        }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    return edges;
}

}  // namespace planner::physics

#include "planner/geometry/boundary_loops.h"

#include <algorithm>
#include <map>
#include <utility>

namespace planner::geometry {

std::vector<std::vector<int>> boundaryLoops(const TriMesh& mesh) {
    // Count undirected uses; a boundary edge is used once, in the direction kept here.
    std::map<std::pair<int, int>, int> uses;
    for (Eigen::Index t = 0; t < mesh.F.rows(); ++t)
        for (int k = 0; k < 3; ++k) {
            const int a = mesh.F(t, k), b = mesh.F(t, (k + 1) % 3);
            ++uses[{std::min(a, b), std::max(a, b)}];
        }
    std::multimap<int, int> next;  // boundary edge a -> b, keyed by a
    for (Eigen::Index t = 0; t < mesh.F.rows(); ++t)
        for (int k = 0; k < 3; ++k) {
            const int a = mesh.F(t, k), b = mesh.F(t, (k + 1) % 3);
            if (a != b && uses[{std::min(a, b), std::max(a, b)}] == 1) next.emplace(a, b);
        }
    std::vector<std::vector<int>> loops;
    while (!next.empty()) {
        auto it = next.begin();
        const int start = it->first;
        std::vector<int> loop{start};
        int current = it->second;
        next.erase(it);
        while (current != start) {
            loop.push_back(current);
            auto step = next.find(current);
            if (step == next.end()) break;  // an open chain (not a manifold boundary): keep what we have
            current = step->second;
            next.erase(step);
        }
        loops.push_back(std::move(loop));
    }
    return loops;
}

}  // namespace planner::geometry

#include "planner/geometry/connected_components.h"

#include <numeric>
#include <vector>

namespace planner::geometry {

namespace {
int findRoot(std::vector<int>& parent, int x) {
    while (parent[static_cast<size_t>(x)] != x) {
        parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
        x = parent[static_cast<size_t>(x)];
    }
    return x;
}
}  // namespace

Eigen::VectorXi connectedComponents(const TriMesh& mesh, int* count) {
    const int n = static_cast<int>(mesh.V.rows());
    std::vector<int> parent(static_cast<size_t>(n));
    std::iota(parent.begin(), parent.end(), 0);
    for (Eigen::Index t = 0; t < mesh.F.rows(); ++t)
        for (int k = 1; k < 3; ++k) {
            const int a = findRoot(parent, mesh.F(t, 0)), b = findRoot(parent, mesh.F(t, k));
            if (a != b) parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
        }
    Eigen::VectorXi ids(n);
    std::vector<int> idOfRoot(static_cast<size_t>(n), -1);
    int next = 0;
    for (int v = 0; v < n; ++v) {
        const int r = findRoot(parent, v);
        if (idOfRoot[static_cast<size_t>(r)] < 0) idOfRoot[static_cast<size_t>(r)] = next++;
        ids(v) = idOfRoot[static_cast<size_t>(r)];
    }
    if (count) *count = next;
    return ids;
}

}  // namespace planner::geometry

#include "planner/geometry/subdivide_midpoint.h"

#include <algorithm>

#include "planner/geometry/edges.h"

namespace planner::geometry {

TriMesh subdivideMidpoint(const TriMesh& mesh) {
    const auto edges = uniqueEdges(mesh);
    const Eigen::Index n = mesh.V.rows();
    TriMesh out;
    out.V.resize(n + static_cast<Eigen::Index>(edges.size()), 3);
    out.V.topRows(n) = mesh.V;
    for (size_t e = 0; e < edges.size(); ++e)
        out.V.row(n + static_cast<Eigen::Index>(e)) = 0.5 * (mesh.V.row(edges[e][0]) + mesh.V.row(edges[e][1]));
    auto mid = [&](int a, int b) {
        const std::array<int, 2> key{std::min(a, b), std::max(a, b)};
        const auto it = std::lower_bound(edges.begin(), edges.end(), key);
        return static_cast<int>(n + (it - edges.begin()));
    };
    out.F.resize(mesh.F.rows() * 4, 3);
    for (Eigen::Index t = 0; t < mesh.F.rows(); ++t) {
        const int a = mesh.F(t, 0), b = mesh.F(t, 1), c = mesh.F(t, 2);
        const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
        out.F.row(4 * t + 0) << a, ab, ca;
        out.F.row(4 * t + 1) << ab, b, bc;
        out.F.row(4 * t + 2) << ca, bc, c;
        out.F.row(4 * t + 3) << ab, bc, ca;
    }
    return out;
}

}  // namespace planner::geometry

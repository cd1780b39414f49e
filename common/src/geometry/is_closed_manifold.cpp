#include "planner/geometry/is_closed_manifold.h"

#include <algorithm>
#include <map>
#include <utility>
#include <vector>

#include "planner/geometry/adjacency.h"

namespace planner::geometry {

bool isClosedManifold(const TriMesh& mesh, std::string* why) {
    auto fail = [why](const std::string& text) {
        if (why) *why = text;
        return false;
    };
    if (why) why->clear();
    if (mesh.F.rows() == 0) return fail("the mesh has no triangles");
    const Eigen::Index n = mesh.V.rows();
    std::map<std::pair<int, int>, int> directed;
    for (Eigen::Index t = 0; t < mesh.F.rows(); ++t) {
        for (int k = 0; k < 3; ++k)
            if (mesh.F(t, k) < 0 || mesh.F(t, k) >= n)
                return fail("triangle " + std::to_string(t) + " has an index out of range");
        if (mesh.F(t, 0) == mesh.F(t, 1) || mesh.F(t, 1) == mesh.F(t, 2) || mesh.F(t, 0) == mesh.F(t, 2))
            return fail("triangle " + std::to_string(t) + " repeats a vertex");
        for (int k = 0; k < 3; ++k) ++directed[{mesh.F(t, k), mesh.F(t, (k + 1) % 3)}];
    }
    for (const auto& [edge, count] : directed) {
        if (count > 1)
            return fail("edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) +
                        " is used twice in the same direction (inconsistent orientation or non-manifold)");
        if (!directed.count({edge.second, edge.first}))
            return fail("edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) +
                        " has no opposite triangle (the mesh has a hole)");
    }
    // Vertex manifoldness: walking the fan of a vertex edge by edge must reach all its triangles.
    const auto vt = vertexTriangles(mesh);
    for (Eigen::Index v = 0; v < n; ++v) {
        const auto& fan = vt[static_cast<size_t>(v)];
        if (fan.empty()) continue;
        // next vertex around v: in triangle (v, a, b) the fan continues to the triangle holding (v, b).
        std::map<int, int> step;  // a -> b for each triangle (v, a, b)
        for (int t : fan)
            for (int k = 0; k < 3; ++k)
                if (mesh.F(t, k) == v) step[mesh.F(t, (k + 1) % 3)] = mesh.F(t, (k + 2) % 3);
        const int start = step.begin()->first;
        int a = start;
        size_t visited = 0;
        do {
            a = step[a];
            ++visited;
        } while (a != start && visited <= fan.size());
        if (visited != fan.size())
            return fail("vertex " + std::to_string(v) + " is non-manifold (its triangles form more than one fan)");
    }
    return true;
}

}  // namespace planner::geometry

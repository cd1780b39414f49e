#include "planner/geometry/pseudo_normals.h"

#include <algorithm>
#include <cmath>

namespace planner::geometry {

PseudoNormals pseudoNormals(const TriMesh& mesh) {
    PseudoNormals n;
    n.face = Vertices::Zero(mesh.F.rows(), 3);
    n.vertex = Vertices::Zero(mesh.V.rows(), 3);
    n.vertexOnBoundary.assign(static_cast<size_t>(mesh.V.rows()), 0);
    for (Eigen::Index t = 0; t < mesh.F.rows(); ++t) {
        const int ids[3] = {mesh.F(t, 0), mesh.F(t, 1), mesh.F(t, 2)};
        const Vec3 p[3] = {mesh.V.row(ids[0]).transpose(), mesh.V.row(ids[1]).transpose(), mesh.V.row(ids[2]).transpose()};
        const Vec3 c = (p[1] - p[0]).cross(p[2] - p[0]);
        const double len = c.norm();
        const Vec3 fn = len > 0 ? Vec3(c / len) : Vec3::Zero();
        n.face.row(t) = fn.transpose();
        for (int k = 0; k < 3; ++k) {
            const Vec3 e1 = p[(k + 1) % 3] - p[k], e2 = p[(k + 2) % 3] - p[k];
            const double l1 = e1.norm(), l2 = e2.norm();
            if (l1 > 0 && l2 > 0) {
                const double angle = std::acos(std::clamp(e1.dot(e2) / (l1 * l2), -1.0, 1.0));
                n.vertex.row(ids[k]) += angle * fn.transpose();
            }
            const auto key = PseudoNormals::edgeKey(ids[k], ids[(k + 1) % 3]);
            auto [it, inserted] = n.edge.try_emplace(key, Vec3::Zero());
            it->second += fn;
            ++n.edgeUses[key];
        }
    }
    for (Eigen::Index v = 0; v < n.vertex.rows(); ++v) {
        const double len = n.vertex.row(v).norm();
        if (len > 0) n.vertex.row(v) /= len;
    }
    for (auto& [key, normal] : n.edge) {
        const double len = normal.norm();
        if (len > 0) normal /= len;
        if (n.edgeUses[key] == 1) {
            n.vertexOnBoundary[static_cast<size_t>(key & 0xffffffffu)] = 1;
            n.vertexOnBoundary[static_cast<size_t>(key >> 32)] = 1;
        }
    }
    return n;
}

}  // namespace planner::geometry

#include "editable_mesh.h"

#include <algorithm>

namespace planner::geometry::detail {

EditableMesh::EditableMesh(const TriMesh& mesh) {
    V.resize(static_cast<size_t>(mesh.V.rows()));
    for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) V[static_cast<size_t>(i)] = mesh.V.row(i).transpose();
    F.resize(static_cast<size_t>(mesh.F.rows()));
    parent.resize(F.size());
    vt.resize(V.size());
    for (Eigen::Index t = 0; t < mesh.F.rows(); ++t) {
        F[static_cast<size_t>(t)] = {mesh.F(t, 0), mesh.F(t, 1), mesh.F(t, 2)};
        parent[static_cast<size_t>(t)] = static_cast<int>(t);
        for (int k = 0; k < 3; ++k) {
            auto& list = vt[static_cast<size_t>(mesh.F(t, k))];
            if (list.empty() || list.back() != t) list.push_back(static_cast<int>(t));
        }
    }
}

std::vector<int> EditableMesh::trianglesWithEdge(int u, int v) const {
    std::vector<int> out;
    for (int t : vt[static_cast<size_t>(u)]) {
        const auto& f = F[static_cast<size_t>(t)];
        if (f[0] == v || f[1] == v || f[2] == v) out.push_back(t);
    }
    return out;
}

void EditableMesh::replaceInList(int vertex, int oldTriangle, int newTriangle) {
    auto& list = vt[static_cast<size_t>(vertex)];
    std::replace(list.begin(), list.end(), oldTriangle, newTriangle);
}

int EditableMesh::splitEdge(int u, int v, const Vec3& p) {
    const int x = vertexCount();
    V.push_back(p);
    vt.emplace_back();
    for (int t : trianglesWithEdge(u, v)) {
        auto f = F[static_cast<size_t>(t)];
        int k = 0;
        while (!((f[k] == u && f[(k + 1) % 3] == v) || (f[k] == v && f[(k + 1) % 3] == u))) ++k;
        const int a = f[k], b = f[(k + 1) % 3], c = f[(k + 2) % 3];
        const int tn = triangleCount();
        F[static_cast<size_t>(t)] = {a, x, c};
        F.push_back({x, b, c});
        parent.push_back(parent[static_cast<size_t>(t)]);
        replaceInList(b, t, tn);
        vt[static_cast<size_t>(c)].push_back(tn);
        vt[static_cast<size_t>(x)].push_back(t);
        vt[static_cast<size_t>(x)].push_back(tn);
    }
    return x;
}

int EditableMesh::splitTriangle(int t, const Vec3& p) {
    const int x = vertexCount();
    V.push_back(p);
    vt.emplace_back();
    const auto f = F[static_cast<size_t>(t)];
    const int t1 = triangleCount(), t2 = t1 + 1;
    F[static_cast<size_t>(t)] = {f[0], f[1], x};
    F.push_back({f[1], f[2], x});
    F.push_back({f[2], f[0], x});
    parent.push_back(parent[static_cast<size_t>(t)]);
    parent.push_back(parent[static_cast<size_t>(t)]);
    vt[static_cast<size_t>(f[0])].push_back(t2);
    vt[static_cast<size_t>(f[1])].push_back(t1);
    replaceInList(f[2], t, t1);
    vt[static_cast<size_t>(f[2])].push_back(t2);
    vt[static_cast<size_t>(x)] = {t, t1, t2};
    return x;
}

Vec3 EditableMesh::normal(int t) const {
    const auto& f = F[static_cast<size_t>(t)];
    const Vec3 n = (V[static_cast<size_t>(f[1])] - V[static_cast<size_t>(f[0])])
                       .cross(V[static_cast<size_t>(f[2])] - V[static_cast<size_t>(f[0])]);
    const double len = n.norm();
    return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

double EditableMesh::area(int t) const {
    const auto& f = F[static_cast<size_t>(t)];
    return 0.5 * (V[static_cast<size_t>(f[1])] - V[static_cast<size_t>(f[0])])
                     .cross(V[static_cast<size_t>(f[2])] - V[static_cast<size_t>(f[0])])
                     .norm();
}

TriMesh EditableMesh::toTriMesh() const {
    TriMesh m;
    m.V.resize(static_cast<Eigen::Index>(V.size()), 3);
    for (size_t i = 0; i < V.size(); ++i) m.V.row(static_cast<Eigen::Index>(i)) = V[i].transpose();
    m.F.resize(static_cast<Eigen::Index>(F.size()), 3);
    for (size_t t = 0; t < F.size(); ++t) m.F.row(static_cast<Eigen::Index>(t)) << F[t][0], F[t][1], F[t][2];
    return m;
}

}  // namespace planner::geometry::detail

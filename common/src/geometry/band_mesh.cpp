#include "band_mesh.h"

#include <algorithm>
#include <cmath>

namespace planner::geometry::detail {

double minAngle(const Vec3& a, const Vec3& b, const Vec3& c) {
    const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm();
    const double area2 = (b - a).cross(c - a).norm();
    if (!(area2 > 0)) return 0.0;
    // The smallest angle is opposite the shortest side: sin = 2A / (product of the other two).
    double angle;
    if (la <= lb && la <= lc)
        angle = std::atan2(area2, (b - a).dot(c - a));
    else if (lb <= lc)
        angle = std::atan2(area2, (a - b).dot(c - b));
    else
        angle = std::atan2(area2, (a - c).dot(b - c));
    return angle;
}

BandMesh::BandMesh(const TriMesh& mesh) {
    V.resize(static_cast<size_t>(mesh.V.rows()));
    for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) V[static_cast<size_t>(i)] = mesh.V.row(i).transpose();
    F.resize(static_cast<size_t>(mesh.F.rows()));
    vt.resize(V.size());
    gone.assign(V.size(), 0);
    dead.assign(F.size(), 0);
    inside.assign(F.size(), 0);
    zone.assign(F.size(), 0);
    for (Eigen::Index t = 0; t < mesh.F.rows(); ++t) {
        F[static_cast<size_t>(t)] = {mesh.F(t, 0), mesh.F(t, 1), mesh.F(t, 2)};
        for (int k = 0; k < 3; ++k) vt[static_cast<size_t>(mesh.F(t, k))].push_back(static_cast<int>(t));
    }
}

std::vector<int> BandMesh::trianglesWithEdge(int u, int v) const {
    std::vector<int> out;
    out.reserve(2);  // a manifold edge's two: one allocation, not two (a hot path of every pass)
    for (int t : vt[static_cast<size_t>(u)]) {
        const auto& f = F[static_cast<size_t>(t)];
        if (f[0] == v || f[1] == v || f[2] == v) out.push_back(t);
    }
    return out;
}

int BandMesh::opposite(int t, int u, int v) const {
    for (int x : F[static_cast<size_t>(t)])
        if (x != u && x != v) return x;
    return -1;
}

std::vector<int> BandMesh::neighbours(int v) const {
    std::vector<int> out;
    out.reserve(2 * vt[static_cast<size_t>(v)].size());
    for (int t : vt[static_cast<size_t>(v)])
        for (int x : F[static_cast<size_t>(t)])
            if (x != v) out.push_back(x);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

int BandMesh::splitEdge(int u, int v, const Vec3& p) {
    const int x = vertexCount();
    V.push_back(p);
    vt.emplace_back();
    gone.push_back(0);
    for (int t : trianglesWithEdge(u, v)) {
        const auto f = F[static_cast<size_t>(t)];
        int k = 0;
        while (!((f[k] == u && f[(k + 1) % 3] == v) || (f[k] == v && f[(k + 1) % 3] == u))) ++k;
        const int a = f[k], b = f[(k + 1) % 3], c = f[(k + 2) % 3];
        const int tn = static_cast<int>(F.size());
        F[static_cast<size_t>(t)] = {a, x, c};
        F.push_back({x, b, c});
        dead.push_back(0);
        inside.push_back(inside[static_cast<size_t>(t)]);
        zone.push_back(zone[static_cast<size_t>(t)]);
        auto& lb = vt[static_cast<size_t>(b)];
        std::replace(lb.begin(), lb.end(), t, tn);
        vt[static_cast<size_t>(c)].push_back(tn);
        vt[static_cast<size_t>(x)].push_back(t);
        vt[static_cast<size_t>(x)].push_back(tn);
    }
    return x;
}

void BandMesh::collapse(int from, int to) {
    const std::vector<int> around = vt[static_cast<size_t>(from)];
    for (int t : around) {
        auto& f = F[static_cast<size_t>(t)];
        if (f[0] == to || f[1] == to || f[2] == to) {
            dead[static_cast<size_t>(t)] = 1;
            for (int x : f)
                if (x != from) {
                    auto& l = vt[static_cast<size_t>(x)];
                    l.erase(std::remove(l.begin(), l.end(), t), l.end());
                }
        } else {
            for (int& x : f)
                if (x == from) x = to;
            vt[static_cast<size_t>(to)].push_back(t);
        }
    }
    vt[static_cast<size_t>(from)].clear();
    gone[static_cast<size_t>(from)] = 1;
}

void BandMesh::flip(int u, int v) {
    const auto both = trianglesWithEdge(u, v);
    if (both.size() != 2) return;
    // t1 holds the directed edge a->b, t2 the edge b->a; the quad is a, d, b, c counter-clockwise.
    int t1 = both[0], t2 = both[1];
    int a = u, b = v;
    {
        const auto& f = F[static_cast<size_t>(t1)];
        int k = 0;
        while (f[k] != u) ++k;
        if (f[(k + 1) % 3] != v) std::swap(t1, t2);
    }
    const int c = opposite(t1, a, b), d = opposite(t2, a, b);
    F[static_cast<size_t>(t1)] = {c, a, d};
    F[static_cast<size_t>(t2)] = {d, b, c};
    auto& la = vt[static_cast<size_t>(a)];
    la.erase(std::remove(la.begin(), la.end(), t2), la.end());
    auto& lb = vt[static_cast<size_t>(b)];
    lb.erase(std::remove(lb.begin(), lb.end(), t1), lb.end());
    vt[static_cast<size_t>(c)].push_back(t2);
    vt[static_cast<size_t>(d)].push_back(t1);
}

Vec3 BandMesh::normal(int t) const {
    const auto& f = F[static_cast<size_t>(t)];
    const Vec3 n = (V[static_cast<size_t>(f[1])] - V[static_cast<size_t>(f[0])])
                       .cross(V[static_cast<size_t>(f[2])] - V[static_cast<size_t>(f[0])]);
    const double len = n.norm();
    return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

double BandMesh::minAngle(int t) const {
    const auto& f = F[static_cast<size_t>(t)];
    return detail::minAngle(V[static_cast<size_t>(f[0])], V[static_cast<size_t>(f[1])], V[static_cast<size_t>(f[2])]);
}

}  // namespace planner::geometry::detail

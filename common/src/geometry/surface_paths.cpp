#include "surface_paths.h"

#include <cmath>
#include <limits>
#include <queue>
#include <unordered_set>

namespace planner::geometry::detail {

namespace {
struct Candidate {
    PathPoint point;
    int triangle = -1;
    double score = -std::numeric_limits<double>::infinity();
};

int otherTriangle(const EditableMesh& mesh, int u, int v, int current) {
    const auto tris = mesh.trianglesWithEdge(u, v);
    if (tris.size() != 2) return -1;  // open boundary or non-manifold: the walk stops here
    return tris[0] == current ? tris[1] : (tris[1] == current ? tris[0] : -1);
}
}  // namespace

bool planePath(const EditableMesh& mesh, int from, int to, const Vec3& normal, double tol,
               std::vector<PathPoint>& path) {
    const Vec3 pa = mesh.V[static_cast<size_t>(from)], pb = mesh.V[static_cast<size_t>(to)];
    Vec3 m = (pb - pa).cross(normal);
    if (!(m.norm() > 1e-12 * (pb - pa).norm()) || !m.allFinite()) return false;
    m.normalize();
    auto s = [&](int vertex) { return m.dot(mesh.V[static_cast<size_t>(vertex)] - pa); };
    auto sideOf = [&](int vertex) {
        if (vertex == from || vertex == to) return 0;
        const double d = s(vertex);
        return std::abs(d) <= tol ? 0 : (d > 0 ? 1 : -1);
    };
    auto edgePoint = [&](int u, int v) {
        const double su = s(u), sv = s(v);
        const double t = su / (su - sv);
        PathPoint p;
        p.u = u;
        p.v = v;
        p.position = (1 - t) * mesh.V[static_cast<size_t>(u)] + t * mesh.V[static_cast<size_t>(v)];
        return p;
    };

    path.clear();
    PathPoint start;
    start.vertex = from;
    start.position = pa;
    path.push_back(start);
    std::unordered_set<int> visitedTriangles, visitedVertices{from};
    Vec3 forward = (pb - pa).normalized();
    int cameThrough = -1;  // the triangle the walk is in when at an edge point
    const size_t maxSteps = mesh.F.size() + 16;
    for (size_t step = 0; step < maxSteps; ++step) {
        const PathPoint cur = path.back();
        PathPoint next;
        if (cur.vertex >= 0) {
            if (cur.vertex == to) return true;
            // Leave the vertex through the triangle of its fan whose plane crossing lies most ahead.
            Candidate best;
            for (int t : mesh.vt[static_cast<size_t>(cur.vertex)]) {
                if (visitedTriangles.count(t)) continue;
                const auto& f = mesh.F[static_cast<size_t>(t)];
                int k = 0;
                while (f[k] != cur.vertex) ++k;
                const int p = f[(k + 1) % 3], q = f[(k + 2) % 3];
                const int sp = sideOf(p), sq = sideOf(q);
                std::vector<PathPoint> options;
                for (int w : {p, q})
                    if (sideOf(w) == 0 && (w == to || !visitedVertices.count(w))) {
                        PathPoint o;
                        o.vertex = w;
                        o.position = mesh.V[static_cast<size_t>(w)];
                        options.push_back(o);
                    }
                if (sp * sq < 0) options.push_back(edgePoint(p, q));
                for (const auto& o : options) {
                    const Vec3 d = o.position - cur.position;
                    const double len = d.norm();
                    if (!(len > 0)) continue;
                    double score = d.dot(forward) / len;
                    if (o.vertex == to) score += 10.0;  // arriving beats everything
                    if (score > best.score) best = {o, t, score};
                }
            }
            if (best.triangle < 0 || best.score <= 0.0) return false;
            visitedTriangles.insert(best.triangle);
            next = best.point;
            cameThrough = best.triangle;
        } else {
            const int t = otherTriangle(mesh, cur.u, cur.v, cameThrough);
            if (t < 0 || visitedTriangles.count(t)) return false;
            visitedTriangles.insert(t);
            const auto& f = mesh.F[static_cast<size_t>(t)];
            int w = f[0];
            for (int k = 0; k < 3; ++k)
                if (f[k] != cur.u && f[k] != cur.v) w = f[k];
            const int sw = sideOf(w);
            if (sw == 0) {
                if (w != to && visitedVertices.count(w)) return false;
                next.vertex = w;
                next.position = mesh.V[static_cast<size_t>(w)];
            } else {
                next = sw == sideOf(cur.u) ? edgePoint(w, cur.v) : edgePoint(cur.u, w);
            }
            cameThrough = t;
        }
        if (next.vertex >= 0) visitedVertices.insert(next.vertex);
        const Vec3 d = next.position - cur.position;
        if (d.norm() > 0) forward = d.normalized();
        path.push_back(next);
    }
    return false;
}

std::vector<int> edgePath(const EditableMesh& mesh, int from, int to) {
    const size_t n = mesh.V.size();
    std::vector<double> dist(n, std::numeric_limits<double>::infinity());
    std::vector<int> prev(n, -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    dist[static_cast<size_t>(from)] = 0;
    queue.push({0.0, from});
    while (!queue.empty()) {
        const auto [d, x] = queue.top();
        queue.pop();
        if (d > dist[static_cast<size_t>(x)]) continue;
        if (x == to) break;
        for (int t : mesh.vt[static_cast<size_t>(x)])
            for (int y : mesh.F[static_cast<size_t>(t)]) {
                if (y == x) continue;
                const double nd = d + (mesh.V[static_cast<size_t>(y)] - mesh.V[static_cast<size_t>(x)]).norm();
                if (nd < dist[static_cast<size_t>(y)]) {
                    dist[static_cast<size_t>(y)] = nd;
                    prev[static_cast<size_t>(y)] = x;
                    queue.push({nd, y});
                }
            }
    }
    if (!std::isfinite(dist[static_cast<size_t>(to)])) return {};
    std::vector<int> path;
    for (int x = to; x >= 0; x = prev[static_cast<size_t>(x)]) path.push_back(x);
    return {path.rbegin(), path.rend()};
}

}  // namespace planner::geometry::detail

#include "planner/geometry/grow_region.h"

#include <algorithm>
#include <cmath>
#include <array>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <utility>

#include "outline_polyline.h"
#include "planner/geometry/boundary_loops.h"

namespace planner::geometry {

namespace {

double triangleArea(const TriMesh& m, int t) {
    const Vec3 a = m.V.row(m.F(t, 0)), b = m.V.row(m.F(t, 1)), c = m.V.row(m.F(t, 2));
    return 0.5 * (b - a).cross(c - a).norm();
}

// #F x 3: the triangle across each edge (k: F(t,k) -> F(t,k+1)), -1 on an open or non-manifold edge.
std::vector<std::array<int, 3>> triangleNeighbours(const TriMesh& m) {
    std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> edges;
    for (Eigen::Index t = 0; t < m.F.rows(); ++t)
        for (int k = 0; k < 3; ++k) {
            const int a = m.F(t, k), b = m.F(t, (k + 1) % 3);
            edges[{std::min(a, b), std::max(a, b)}].push_back({static_cast<int>(t), k});
        }
    std::vector<std::array<int, 3>> out(static_cast<size_t>(m.F.rows()), {-1, -1, -1});
    for (const auto& [key, uses] : edges)
        if (uses.size() == 2) {
            out[static_cast<size_t>(uses[0].first)][static_cast<size_t>(uses[0].second)] = uses[1].first;
            out[static_cast<size_t>(uses[1].first)][static_cast<size_t>(uses[1].second)] = uses[0].first;
        }
    return out;
}

// Distance along edges from the outline, walking only through triangles outside the region.
std::vector<double> distanceOutside(const TriMesh& m, const std::vector<char>& inRegion, const std::vector<int>& outline) {
    const auto n = static_cast<size_t>(m.V.rows());
    std::vector<std::vector<std::pair<int, double>>> next(n);
    for (Eigen::Index t = 0; t < m.F.rows(); ++t) {
        if (inRegion[static_cast<size_t>(t)]) continue;
        for (int k = 0; k < 3; ++k) {
            const int a = m.F(t, k), b = m.F(t, (k + 1) % 3);
            const double l = (m.V.row(a) - m.V.row(b)).norm();
            next[static_cast<size_t>(a)].push_back({b, l});
            next[static_cast<size_t>(b)].push_back({a, l});
        }
    }
    std::vector<double> dist(n, std::numeric_limits<double>::infinity());
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    for (int v : outline) {
        dist[static_cast<size_t>(v)] = 0;
        queue.push({0.0, v});
    }
    while (!queue.empty()) {
        const auto [d, x] = queue.top();
        queue.pop();
        if (d > dist[static_cast<size_t>(x)]) continue;
        for (const auto& [y, l] : next[static_cast<size_t>(x)])
            if (d + l < dist[static_cast<size_t>(y)]) {
                dist[static_cast<size_t>(y)] = d + l;
                queue.push({d + l, y});
            }
    }
    return dist;
}

// The patch's triangles as a mesh of their own (same vertex indices), for its boundary.
TriMesh subMesh(const TriMesh& m, const std::vector<int>& triangles) {
    TriMesh sub;
    sub.V = m.V;
    sub.F.resize(static_cast<Eigen::Index>(triangles.size()), 3);
    for (size_t i = 0; i < triangles.size(); ++i) sub.F.row(static_cast<Eigen::Index>(i)) = m.F.row(triangles[i]);
    return sub;
}

// Fills the pockets of the surface the patch encloses: components of the rest that touch no
// open edge and are smaller than the patch.
void fillPockets(const TriMesh& m, const std::vector<std::array<int, 3>>& adjacency, std::vector<char>& inPatch) {
    const auto nf = static_cast<size_t>(m.F.rows());
    double patchArea = 0.0;
    for (size_t t = 0; t < nf; ++t)
        if (inPatch[t]) patchArea += triangleArea(m, static_cast<int>(t));
    std::vector<int> component(nf, -1);
    for (size_t seed = 0; seed < nf; ++seed) {
        if (inPatch[seed] || component[seed] >= 0) continue;
        std::vector<int> members{static_cast<int>(seed)}, stack{static_cast<int>(seed)};
        component[seed] = static_cast<int>(seed);
        bool open = false;
        double area = 0.0;
        while (!stack.empty()) {
            const int t = stack.back();
            stack.pop_back();
            area += triangleArea(m, t);
            for (int k = 0; k < 3; ++k) {
                const int n = adjacency[static_cast<size_t>(t)][static_cast<size_t>(k)];
                if (n < 0) {
                    open = true;
                    continue;
                }
                if (inPatch[static_cast<size_t>(n)] || component[static_cast<size_t>(n)] >= 0) continue;
                component[static_cast<size_t>(n)] = static_cast<int>(seed);
                members.push_back(n);
                stack.push_back(n);
            }
        }
        if (!open && area < patchArea)
            for (int t : members) inPatch[static_cast<size_t>(t)] = 1;
    }
}

bool isDisc(const TriMesh& m, const std::vector<int>& triangles, std::vector<int>& loop) {
    const TriMesh sub = subMesh(m, triangles);
    const auto loops = boundaryLoops(sub);
    if (loops.size() != 1) return false;
    loop = loops.front();
    std::vector<int> sorted = loop;
    std::sort(sorted.begin(), sorted.end());
    return std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();  // not pinched
}

}  // namespace

GrownRegion growRegion(const Region& region, double width) {
    const TriMesh& m = region.surface;
    const auto nf = static_cast<size_t>(m.F.rows());
    std::vector<char> inRegion(nf, 0);
    for (int t : region.triangles) inRegion[static_cast<size_t>(t)] = 1;
    const auto adjacency = triangleNeighbours(m);
    // How far a vertex is from the outline: the straight distance to the outline's polyline, so
    // that the band ends on the same curve whatever the triangulation (a path along edges is up to
    // ~15 % longer than the surface's distance, by an amount that depends on how the triangles
    // lie: two triangulations of one cheek clamped their skin up to a millimetre apart). Only
    // vertices reachable outside the region within 1.5 x the width along edges count, so the band
    // does not jump across a fold to skin that is near in space only. Where that band is not a
    // disc (beside a hole of the scan, which the straight distance reaches sooner), the path's
    // band of the same width is tried before the width is halved.
    std::vector<double> straight, path;
    if (width > 0) {
        path = distanceOutside(m, inRegion, region.boundaryLoop);
        std::vector<Vec3> loop;
        for (int v : region.boundaryLoop) loop.push_back(m.V.row(v).transpose());
        const detail::OutlinePolyline outline(std::move(loop));
        straight.assign(path.size(), std::numeric_limits<double>::infinity());
        for (size_t v = 0; v < path.size(); ++v)
            if (path[v] <= 1.5 * width)
                straight[v] = std::min(path[v], outline.distance(m.V.row(static_cast<Eigen::Index>(v)).transpose(), path[v]));
    }

    for (int attempt = 0; width > 0; ++attempt) {
        const double w = width * std::pow(0.5, attempt / 2);
        const std::vector<double>& dist = attempt % 2 == 0 ? straight : path;
        std::vector<char> inPatch = inRegion;
        for (size_t t = 0; t < nf; ++t) {
            if (inPatch[t]) continue;
            bool near = true;
            for (int k = 0; k < 3; ++k) near &= dist[static_cast<size_t>(m.F(static_cast<Eigen::Index>(t), k))] <= w;
            inPatch[t] = near;
        }
        fillPockets(m, adjacency, inPatch);
        std::vector<int> triangles;
        for (size_t t = 0; t < nf; ++t)
            if (inPatch[t]) triangles.push_back(static_cast<int>(t));
        std::vector<int> loop;
        if (triangles.size() == region.triangles.size() || !isDisc(m, triangles, loop)) {
            if (w < 1e-3 * width) break;
            continue;
        }
        GrownRegion out;
        out.width = w;
        Region& p = out.patch;
        p.surface = m;
        p.triangles = std::move(triangles);
        p.boundaryLoop = loop;  // boundaryLoops orders it the way the patch's triangles use each edge
        p.fixed = loop;
        std::sort(p.fixed.begin(), p.fixed.end());
        for (int t : p.triangles) {
            p.area += triangleArea(m, t);
            for (int k = 0; k < 3; ++k) p.vertices.push_back(m.F(t, k));
        }
        std::sort(p.vertices.begin(), p.vertices.end());
        p.vertices.erase(std::unique(p.vertices.begin(), p.vertices.end()), p.vertices.end());
        p.curve = region.curve;
        p.spanningArea = region.spanningArea;
        p.edgePathSegments = region.edgePathSegments;
        return out;
    }
    return GrownRegion{region, 0.0};
}

}  // namespace planner::geometry

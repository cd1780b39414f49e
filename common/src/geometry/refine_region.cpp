#include "planner/geometry/refine_region.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "planner/geometry/adjacency.h"

// Red-green refinement by edge marking, iterated: every pass marks the region's edges longer than
// the target, closes the marking by adding the longest edge of every triangle that has a marked
// edge (so each triangle is cut from the midpoint of its longest edge: angles stay bounded, as in
// longest-edge bisection), then cuts every triangle by one of the 1-, 2- or 3-edge patterns. All
// new vertices are edge midpoints, so the surface is the same set of points; every marked edge is
// split in both of its triangles, so the result is conforming. The closure spreads the cuts
// into the ring (never past it, except across a region edge when the ring is empty), so the
// density falls off around the region instead of jumping at its boundary.

namespace planner::geometry {

namespace {
std::uint64_t key(int a, int b) {
    const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
    return lo << 32 | hi;
}

struct EdgeInfo {
    int triangles = 0;
    bool inZone = true;     // every triangle on it is in the zone
    bool inRegion = false;  // a region triangle is on it
};

using RefineFaces = std::vector<std::array<int, 3>>;  // #F of (a, b, c), growing as triangles are cut
using RefineMidpoints = std::unordered_map<std::uint64_t, int>;  // edge key -> its midpoint's vertex

// The ring: triangles whose vertices are all within ringWidth (along edges) of the region's
// vertices are added to inZone (#F, 1 = may be cut). Distances run along edges, not straight, so
// the ring does not jump across a fold to the other side of a nose or a lip.
void markRefineRing(const TriMesh& s, const std::vector<Vec3>& V, const RefineFaces& F,
                    const std::vector<int>& regionVertices, double ringWidth, std::vector<char>& inZone) {
    const auto neighbours = vertexNeighbours(s);
    std::vector<double> dist(V.size(), std::numeric_limits<double>::infinity());
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    for (int v : regionVertices) {
        dist[static_cast<size_t>(v)] = 0;
        queue.push({0.0, v});
    }
    while (!queue.empty()) {
        const auto [d, x] = queue.top();
        queue.pop();
        if (d > dist[static_cast<size_t>(x)] || d > ringWidth) continue;
        for (int y : neighbours[static_cast<size_t>(x)]) {
            const double nd = d + (V[static_cast<size_t>(y)] - V[static_cast<size_t>(x)]).norm();
            if (nd < dist[static_cast<size_t>(y)] && nd <= ringWidth) {
                dist[static_cast<size_t>(y)] = nd;
                queue.push({nd, y});
            }
        }
    }
    for (size_t t = 0; t < F.size(); ++t) {
        bool near = true;
        for (int v : F[t]) near = near && dist[static_cast<size_t>(v)] <= ringWidth;
        if (near) inZone[t] = 1;
    }
}

// Only triangles of the zone and those touching it can change or matter: the passes look at
// them alone, so refining a cheek does not walk the whole head each pass. Returns their indices
// into F, ascending.
std::vector<int> trianglesTouchingRefineZone(size_t vertexCount, const RefineFaces& F, const std::vector<char>& inZone) {
    std::vector<int> active;
    std::vector<char> nearZone(vertexCount, 0);
    for (size_t t = 0; t < F.size(); ++t)
        if (inZone[t])
            for (int v : F[t]) nearZone[static_cast<size_t>(v)] = 1;
    for (size_t t = 0; t < F.size(); ++t)
        if (nearZone[static_cast<size_t>(F[t][0])] || nearZone[static_cast<size_t>(F[t][1])] ||
            nearZone[static_cast<size_t>(F[t][2])])
            active.push_back(static_cast<int>(t));
    return active;
}

double refineEdgeLength(const std::vector<Vec3>& V, int a, int b) {
    return (V[static_cast<size_t>(a)] - V[static_cast<size_t>(b)]).norm();
}

// One pass's marking: the edges to split. Only region edges longer than the target start a cut
// (a ring triangle with a long edge on the zone's border could otherwise never get below the
// target and would be cut forever); the closure then adds the longest edge of every triangle
// with a marked edge, so each triangle is cut from the midpoint of its longest edge. An edge may
// be split when both its sides are in the zone, or when it is a region edge (then a triangle
// outside the zone may be cut too, only when the ring is too thin). Empty when nothing is long.
std::unordered_set<std::uint64_t> markRefineEdges(const std::vector<Vec3>& V, const RefineFaces& F,
                                                  const std::vector<int>& active, const std::vector<char>& inRegion,
                                                  const std::vector<char>& inZone, double targetEdge) {
    std::unordered_map<std::uint64_t, EdgeInfo> edges;
    edges.reserve(active.size() * 2);
    for (int ti : active)
        for (int k = 0; k < 3; ++k) {
            const auto t = static_cast<size_t>(ti);
            EdgeInfo& e = edges[key(F[t][k], F[t][(k + 1) % 3])];
            ++e.triangles;
            e.inZone = e.inZone && inZone[t];
            e.inRegion = e.inRegion || inRegion[t];
        }
    auto splittable = [&](std::uint64_t k) {
        const EdgeInfo& e = edges.at(k);
        return e.inZone || e.inRegion;
    };
    auto length = [&](int a, int b) { return refineEdgeLength(V, a, b); };
    std::unordered_set<std::uint64_t> marked;
    std::vector<int> work;
    for (int ti : active) {
        const auto t = static_cast<size_t>(ti);
        if (!inRegion[t]) continue;
        for (int k = 0; k < 3; ++k) {
            const int a = F[t][k], b = F[t][(k + 1) % 3];
            if (length(a, b) > targetEdge && splittable(key(a, b))) marked.insert(key(a, b));
        }
    }
    if (marked.empty()) return marked;
    // Closure: a triangle with a marked edge is cut from its longest edge.
    std::unordered_map<std::uint64_t, std::vector<int>> trianglesOf;
    trianglesOf.reserve(edges.size());
    for (int t : active)
        for (int k = 0; k < 3; ++k)
            trianglesOf[key(F[static_cast<size_t>(t)][k], F[static_cast<size_t>(t)][(k + 1) % 3])].push_back(t);
    for (auto k : marked)
        for (int t : trianglesOf[k]) work.push_back(t);
    while (!work.empty()) {
        const int t = work.back();
        work.pop_back();
        const auto& f = F[static_cast<size_t>(t)];
        int longest = 0;
        for (int k = 1; k < 3; ++k)
            if (length(f[k], f[(k + 1) % 3]) > length(f[longest], f[(longest + 1) % 3])) longest = k;
        const auto lk = key(f[longest], f[(longest + 1) % 3]);
        if (marked.count(lk) || !splittable(lk)) continue;
        marked.insert(lk);
        for (int n : trianglesOf[lk]) work.push_back(n);
    }
    return marked;
}

// Cuts every active triangle with a marked edge by the 1-, 2- or 3-edge pattern, from the
// midpoint of its longest marked edge. The first piece replaces the triangle in F, the others
// are appended to F (and to active, inRegion, inZone, which they inherit), so indices of uncut
// triangles never change. midpoint holds every marked edge.
void cutMarkedTriangles(const std::vector<Vec3>& V, const std::unordered_set<std::uint64_t>& marked,
                        const RefineMidpoints& midpoint, RefineFaces& F, std::vector<int>& active,
                        std::vector<char>& inRegion, std::vector<char>& inZone) {
    auto length = [&](int a, int b) { return refineEdgeLength(V, a, b); };
    const size_t activeBefore = active.size();
    for (size_t i = 0; i < activeBefore; ++i) {
        const auto t = static_cast<size_t>(active[i]);
        const auto f = F[t];
        int pivot = -1;
        for (int k = 0; k < 3; ++k)
            if (marked.count(key(f[k], f[(k + 1) % 3])) &&
                (pivot < 0 || length(f[k], f[(k + 1) % 3]) > length(f[pivot], f[(pivot + 1) % 3])))
                pivot = k;
        if (pivot < 0) continue;
        const int a = f[pivot], b = f[(pivot + 1) % 3], c = f[(pivot + 2) % 3];
        const int m = midpoint.at(key(a, b));
        const bool bcMarked = marked.count(key(b, c)) > 0, caMarked = marked.count(key(c, a)) > 0;
        std::array<std::array<int, 3>, 4> pieces{};
        size_t count = 0;
        if (bcMarked && caMarked) {
            const int m2 = midpoint.at(key(b, c)), m3 = midpoint.at(key(c, a));
            pieces = {{{a, m, m3}, {m, b, m2}, {m3, m2, c}, {m, m2, m3}}};
            count = 4;
        } else if (bcMarked) {
            const int m2 = midpoint.at(key(b, c));
            pieces = {{{a, m, c}, {m, b, m2}, {m, m2, c}}};
            count = 3;
        } else if (caMarked) {
            const int m3 = midpoint.at(key(c, a));
            pieces = {{{m, b, c}, {a, m, m3}, {m3, m, c}}};
            count = 3;
        } else {
            pieces = {{{a, m, c}, {m, b, c}}};
            count = 2;
        }
        F[t] = pieces[0];
        for (size_t p = 1; p < count; ++p) {
            active.push_back(static_cast<int>(F.size()));
            F.push_back(pieces[p]);
            inRegion.push_back(inRegion[t]);
            inZone.push_back(inZone[t]);
        }
    }
}

// The region's boundary loop with each edge replaced by the chain of midpoints it was cut into
// (an edge may have been cut again in a later pass: the chain is walked depth first).
std::vector<int> refinedBoundaryLoop(const std::vector<int>& boundaryLoop, const RefineMidpoints& midpoint) {
    std::vector<int> loop;
    std::vector<std::pair<int, int>> stack;
    const size_t n = boundaryLoop.size();
    for (size_t i = 0; i < n; ++i) {
        stack.push_back({boundaryLoop[i], boundaryLoop[(i + 1) % n]});
        while (!stack.empty()) {
            const auto [u, v] = stack.back();
            stack.pop_back();
            const auto it = midpoint.find(key(u, v));
            if (it == midpoint.end()) {
                loop.push_back(u);
                continue;
            }
            stack.push_back({it->second, v});  // processed after (u, m)
            stack.push_back({u, it->second});
        }
    }
    return loop;
}

// The refined region: V #V x 3 (the input's rows first, bitwise), F #F x 3, its region triangles
// (inRegion), their vertices and area; boundary and fixed vertices are left to the caller.
Region assembleRefinedRegion(const TriMesh& input, const std::vector<Vec3>& V, const RefineFaces& F,
                             const std::vector<char>& inRegion) {
    Region out;
    out.surface.V.resize(static_cast<Eigen::Index>(V.size()), 3);
    for (size_t i = 0; i < V.size(); ++i) out.surface.V.row(static_cast<Eigen::Index>(i)) = V[i].transpose();
    // The input rows are copied back untouched, so original coordinates stay bitwise equal.
    out.surface.V.topRows(input.V.rows()) = input.V;
    out.surface.F.resize(static_cast<Eigen::Index>(F.size()), 3);
    for (size_t t = 0; t < F.size(); ++t) {
        out.surface.F.row(static_cast<Eigen::Index>(t)) << F[t][0], F[t][1], F[t][2];
        if (inRegion[t]) out.triangles.push_back(static_cast<int>(t));
    }
    std::vector<int> vertices;
    for (int t : out.triangles) {
        out.area += 0.5 * (V[static_cast<size_t>(F[static_cast<size_t>(t)][1])] - V[static_cast<size_t>(F[static_cast<size_t>(t)][0])])
                              .cross(V[static_cast<size_t>(F[static_cast<size_t>(t)][2])] - V[static_cast<size_t>(F[static_cast<size_t>(t)][0])])
                              .norm();
        for (int v : F[static_cast<size_t>(t)]) vertices.push_back(v);
    }
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    out.vertices = std::move(vertices);
    return out;
}
}  // namespace

Region refineRegion(const Region& region, double targetEdge, double ringWidth) {
    if (!(targetEdge > 0.0) || !std::isfinite(targetEdge))
        throw std::invalid_argument("refineRegion: the target edge length must be positive");
    if (!(ringWidth >= 0.0) || !std::isfinite(ringWidth))
        throw std::invalid_argument("refineRegion: the ring width must not be negative");
    const TriMesh& s = region.surface;
    std::vector<Vec3> V(static_cast<size_t>(s.V.rows()));
    for (Eigen::Index i = 0; i < s.V.rows(); ++i) V[static_cast<size_t>(i)] = s.V.row(i).transpose();
    RefineFaces F(static_cast<size_t>(s.F.rows()));
    for (Eigen::Index t = 0; t < s.F.rows(); ++t) F[static_cast<size_t>(t)] = {s.F(t, 0), s.F(t, 1), s.F(t, 2)};
    std::vector<char> inRegion(F.size(), 0), inZone(F.size(), 0);
    for (int t : region.triangles) inRegion[static_cast<size_t>(t)] = inZone[static_cast<size_t>(t)] = 1;
    markRefineRing(s, V, F, region.vertices, ringWidth, inZone);
    std::vector<int> active = trianglesTouchingRefineZone(V.size(), F, inZone);

    RefineMidpoints midpoint;  // every edge ever split -> its midpoint
    constexpr int kMaxPasses = 64;
    for (int pass = 0; pass < kMaxPasses; ++pass) {
        const auto marked = markRefineEdges(V, F, active, inRegion, inZone, targetEdge);
        if (marked.empty()) break;
        for (auto k : marked) {
            const int a = static_cast<int>(k >> 32), b = static_cast<int>(k & 0xffffffffu);
            midpoint[k] = static_cast<int>(V.size());
            V.push_back(0.5 * (V[static_cast<size_t>(a)] + V[static_cast<size_t>(b)]));
        }
        cutMarkedTriangles(V, marked, midpoint, F, active, inRegion, inZone);
    }

    Region out = assembleRefinedRegion(s, V, F, inRegion);
    out.boundaryLoop = refinedBoundaryLoop(region.boundaryLoop, midpoint);
    out.fixed = out.boundaryLoop;
    std::sort(out.fixed.begin(), out.fixed.end());
    return out;
}

}  // namespace planner::geometry

#include "planner/geometry/closing.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <map>
#include <set>
#include <unordered_map>
#include <utility>

namespace planner::geometry {

namespace {

using ClosingTriangles = std::vector<std::array<int, 3>>;  // #T of closed-mesh-local (a, b, c)

// The closed mesh while it grows: positions (#V), triangles, for each vertex its surface vertex
// (toSurface, #V, -1 for one the closing added) and the fixed vertices. The region's part comes
// first; a closing appends to all four together so they stay one numbering.
struct ClosingBuild {
    std::vector<Vec3> positions;
    ClosingTriangles tris;
    std::vector<int> toSurface, fixed;
};

// The lid's apex at the centre of mass of the boundary curve (edges weighted by length, so a
// stretch the cut filled with close vertices does not pull it aside).
Vec3 fanLidApex(const TriMesh& surface, const std::vector<int>& boundaryLoop) {
    const size_t loopSize = boundaryLoop.size();
    Vec3 centre = Vec3::Zero();
    double totalLength = 0.0;
    for (size_t k = 0; k < loopSize; ++k) {
        const Vec3 a = surface.V.row(boundaryLoop[k]).transpose();
        const Vec3 b = surface.V.row(boundaryLoop[(k + 1) % loopSize]).transpose();
        const double length = (b - a).norm();
        centre += 0.5 * length * (a + b);
        totalLength += length;
    }
    if (totalLength > 0) {
        centre /= totalLength;
    } else {
        centre = surface.V.row(boundaryLoop[0]).transpose();
    }
    return centre;
}

// The fan lid: one fixed apex, its triangles using every boundary edge backwards, so the closed
// surface stays consistently oriented. local maps surface vertices to closed-mesh vertices.
void addFanLid(const Region& region, const std::unordered_map<int, int>& local, ClosingBuild& build) {
    const int apex = static_cast<int>(build.positions.size());
    build.positions.push_back(fanLidApex(region.surface, region.boundaryLoop));
    build.toSurface.push_back(-1);
    build.fixed.push_back(apex);
    const size_t n = region.boundaryLoop.size();
    for (size_t k = 0; k < n; ++k) {
        const int a = local.at(region.boundaryLoop[k]), b = local.at(region.boundaryLoop[(k + 1) % n]);
        build.tris.push_back({b, a, apex});
    }
}

// Edges (lower index first) that two or more of tris share.
std::set<std::pair<int, int>> closingInteriorEdges(const ClosingTriangles& tris) {
    std::set<std::pair<int, int>> seenEdge, interiorEdge;
    for (const auto& f : tris)
        for (int k = 0; k < 3; ++k) {
            const auto e = std::make_pair(std::min(f[static_cast<size_t>(k)], f[static_cast<size_t>((k + 1) % 3)]),
                                          std::max(f[static_cast<size_t>(k)], f[static_cast<size_t>((k + 1) % 3)]));
            if (!seenEdge.insert(e).second) interiorEdge.insert(e);
        }
    return interiorEdge;
}

// The double layer: a flipped copy of the region's regionCount vertices and its triangles
// (build.tris on entry), sharing the boundary vertices (onBoundary, #regionCount): closed (each
// edge used once each way) and of zero volume until the free layer moves.
void addDoubleLayer(const std::vector<char>& onBoundary, int regionCount, ClosingBuild& build) {
    const std::set<std::pair<int, int>> interiorEdge = closingInteriorEdges(build.tris);
    std::vector<Vec3>& positions = build.positions;
    ClosingTriangles& tris = build.tris;
    std::vector<int> copy(static_cast<size_t>(regionCount), -1);
    for (int i = 0; i < regionCount; ++i) {
        if (onBoundary[static_cast<size_t>(i)]) {
            copy[static_cast<size_t>(i)] = i;
            continue;
        }
        copy[static_cast<size_t>(i)] = static_cast<int>(positions.size());
        positions.push_back(positions[static_cast<size_t>(i)]);
        build.toSurface.push_back(-1);
        build.fixed.push_back(copy[static_cast<size_t>(i)]);
    }
    // An interior edge joining two boundary vertices (a chord) would appear twice in the same
    // direction, once per layer. In the copy such an edge gets a midpoint, and each copied
    // triangle touching one is fanned around its centroid (both added, fixed, and flat, so the
    // copy stays the same surface and the volume stays 0).
    std::map<std::pair<int, int>, int> chordMid;
    auto key = [](int a, int b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
    auto isChord = [&](int a, int b) {
        return onBoundary[static_cast<size_t>(a)] && onBoundary[static_cast<size_t>(b)] && interiorEdge.count(key(a, b));
    };
    auto addFixed = [&](const Vec3& p) {
        const int index = static_cast<int>(positions.size());
        positions.push_back(p);
        build.toSurface.push_back(-1);
        build.fixed.push_back(index);
        return index;
    };
    const size_t regionTris = tris.size();
    for (size_t t = 0; t < regionTris; ++t) {
        const auto f = tris[t];
        const std::array<int, 3> g{f[0], f[2], f[1]};  // reversed, in region-local indices
        bool anyChord = false;
        for (int k = 0; k < 3; ++k) anyChord = anyChord || isChord(g[static_cast<size_t>(k)], g[static_cast<size_t>((k + 1) % 3)]);
        auto c = [&](int v) { return copy[static_cast<size_t>(v)]; };
        if (!anyChord) {
            tris.push_back({c(g[0]), c(g[1]), c(g[2])});
            continue;
        }
        const int centre = addFixed((positions[static_cast<size_t>(g[0])] + positions[static_cast<size_t>(g[1])] +
                                     positions[static_cast<size_t>(g[2])]) /
                                    3.0);
        for (int k = 0; k < 3; ++k) {
            const int a = g[static_cast<size_t>(k)], b = g[static_cast<size_t>((k + 1) % 3)];
            if (!isChord(a, b)) {
                tris.push_back({c(a), c(b), centre});
                continue;
            }
            auto it = chordMid.find(key(a, b));
            if (it == chordMid.end())
                it = chordMid
                         .emplace(key(a, b), addFixed(0.5 * (positions[static_cast<size_t>(a)] +
                                                             positions[static_cast<size_t>(b)])))
                         .first;
            tris.push_back({c(a), it->second, centre});
            tris.push_back({it->second, c(b), centre});
        }
    }
}

}  // namespace

ClosedRegion closeRegion(const Region& region, Closing closing) {
    if (region.triangles.empty() || region.boundaryLoop.size() < 3)
        throw RegionError("The region is empty or has no boundary; it cannot be closed.");
    ClosedRegion out;
    out.closing = closing;
    ClosingBuild build;
    // The region's vertices first, renumbered from 0 in the order of region.vertices.
    std::unordered_map<int, int> local;
    for (int v : region.vertices) {
        local.emplace(v, static_cast<int>(build.toSurface.size()));
        build.toSurface.push_back(v);
    }
    std::vector<char> onBoundary(build.toSurface.size(), 0);
    for (int v : region.boundaryLoop) onBoundary[static_cast<size_t>(local.at(v))] = 1;
    const int regionCount = static_cast<int>(build.toSurface.size());
    for (int t : region.triangles)
        build.tris.push_back({local.at(region.surface.F(t, 0)), local.at(region.surface.F(t, 1)),
                              local.at(region.surface.F(t, 2))});
    for (int v : build.toSurface) build.positions.push_back(region.surface.V.row(v).transpose());

    for (int i = 0; i < regionCount; ++i) (onBoundary[static_cast<size_t>(i)] ? build.fixed : out.movable).push_back(i);

    if (closing == Closing::Fan) addFanLid(region, local, build);
    else addDoubleLayer(onBoundary, regionCount, build);
    out.toSurface = std::move(build.toSurface);
    out.fixed = std::move(build.fixed);
    std::sort(out.fixed.begin(), out.fixed.end());
    const std::vector<Vec3>& positions = build.positions;
    const ClosingTriangles& tris = build.tris;
    out.mesh.V.resize(static_cast<Eigen::Index>(positions.size()), 3);
    for (size_t i = 0; i < positions.size(); ++i) out.mesh.V.row(static_cast<Eigen::Index>(i)) = positions[i].transpose();
    out.mesh.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
    for (size_t t = 0; t < tris.size(); ++t) out.mesh.F.row(static_cast<Eigen::Index>(t)) << tris[t][0], tris[t][1], tris[t][2];
    return out;
}

}  // namespace planner::geometry

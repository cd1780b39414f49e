#include "planner/geometry/remesh_band.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <limits>
#include <stdexcept>
#include <utility>

#include "band_mesh.h"
#include "closest_point_on_triangle.h"
#include "outline_polyline.h"
#include "planner/geometry/bvh.h"

// Isotropic remeshing (Botsch & Kobbelt 2004) of the region and a ring around its outline,
// on a BandMesh that holds the whole surface (so the link condition sees edges outside the
// zone too) but changes only the zone's triangles. Constraints:
// - fixed vertices: on the zone's border or an open boundary of the scan, the scan's vertices
//   on the outline and the outline's corners; never moved or removed;
// - the scan's vertices (index < inputVertexCount) keep their index and are removed only inside
//   the band (region + ring), where a crumpled patch of the scan would otherwise keep its
//   slivers: a removed one stays in the vertex list, unreferenced, at its place, and the surface
//   that replaces it passes within the outline tolerance of it;
// - the scan's vertices on a crease or fold move nowhere (they may be removed as above);
// - outline edges are split and collapsed only along the outline, never flipped; outline
//   vertices move only along the input outline polyline (arc-length parameter s);
// - every new or moved vertex off the outline is projected onto the input zone's triangles;
// - no operation may leave a triangle whose normal is more than 60 degrees from the input
//   surface's normal at its vertices, or a degenerate one.

namespace planner::geometry {
namespace {

using detail::BandMesh;
using detail::OutlinePolyline;

constexpr double kPi = 3.14159265358979323846;
constexpr double kOutlineTolerance = 0.05;             // chord deviation, in targetEdge
constexpr double kCornerAngle = 20.0 * kPi / 180.0;    // an outline turn this sharp is pinned
constexpr double kSmoothFloor = 10.0 * kPi / 180.0;    // remeshing passes never go below this...
constexpr int kRemeshIterations = 5;
constexpr int kQualityRounds = 8;
constexpr char kPinned = 1, kStill = 2;

using Tri = std::array<int, 3>;

class Remesher {
public:
    Remesher(const Region& region, const RemeshBandOptions& options);
    Region run(RemeshBandStats* stats);

private:
    // Setup.
    void buildZone();
    void buildProjection();
    // Vertex state.
    void addVertex();
    void updateVertex(int v);
    double edgeTarget(int a, int b) const { return 0.5 * (target_[static_cast<size_t>(a)] + target_[static_cast<size_t>(b)]); }
    std::pair<Vec3, Vec3> project(const Vec3& p) const;  // position, unit normal
    // project(p), false when the closest point's normal is more than 60 degrees from `normal` or
    // the point is more than h/2 away.
    bool projectNear(const Vec3& p, const Vec3& normal, Vec3& position, Vec3& n) const;
    bool isLoopEdge(int a, int b) const {
        return onLoop_[static_cast<size_t>(a)] && onLoop_[static_cast<size_t>(b)] &&
               (next_[static_cast<size_t>(a)] == b || next_[static_cast<size_t>(b)] == a);
    }
    // The two zone triangles of an interior edge of the zone, or false.
    bool zoneEdge(int a, int b, std::vector<int>& tris) const;
    // Minimum angle of the triangles, with vertex `moved` at p (moved < 0: none); -1 when one
    // of them is degenerate or turned over.
    double evaluate(const std::vector<Tri>& tris, int moved, const Vec3& p) const;
    double fanMin(int v) const;
    double distanceTo(const std::vector<Tri>& tris, const Vec3& p) const;
    std::vector<Tri> fan(int v) const;
    // Operations; each checks its own validity and returns whether it was done.
    bool trySplit(int a, int b);
    bool tryCollapse(int from, int to, double maxLengthFactor, double floor);  // floor < 0: the passes' rule
    bool tryFlip(int a, int b, bool valenceMode);
    bool trySmooth(int v);
    bool tryImprove(int v);  // hill climbing of the fan's min angle
    bool moveVertex(int v, const Vec3& p, const Vec3& n, double s, double minAllowed);
    // Passes.
    // keep(a, b): which edges to return (all by default), tested before the sort.
    std::vector<std::pair<int, int>> zoneEdges(const std::function<bool(int, int)>& keep = nullptr) const;
    template <class Visit>
    void forZoneRows(Visit&& visit) const {
        for (int t : zoneRows_)
            if (!m_.dead[static_cast<size_t>(t)]) visit(t);
        for (int t = nFIn_; t < static_cast<int>(m_.F.size()); ++t)
            if (!m_.dead[static_cast<size_t>(t)]) visit(t);
    }
    int splitPass();
    int collapsePass();
    int flipPass(bool valenceMode);
    void smoothPass();
    int qualityRound();
    bool lengthBad(int t) const;
    Region assemble(RemeshBandStats* stats) const;
    void debugReport() const;

    const Region& region_;
    RemeshBandOptions o_;
    double h_;
    BandMesh m_;
    int nIn_ = 0;
    int nFIn_ = 0;
    OutlinePolyline poly_;
    double tolerance_;
    double ringStart_ = 0, zoneRadius_ = 0, borderEdge_ = 0, gradeEnd_ = 0;
    // Per vertex.
    // fixed_: kPinned never moves nor goes, kStill (a scan vertex on a crease or fold) never moves.
    std::vector<char> fixed_, onLoop_, openBoundary_, corner_;  // corners do not slide (but may be collapsed)
    std::vector<int> next_, prev_;
    std::vector<double> s_, dist_, target_;
    std::vector<Vec3> refN_;
    int loopSize_ = 0;
    // Projection onto the input zone.
    TriangleBvh bvh_;
    std::vector<Vec3> bvhNormal_;
    std::vector<int> zoneRows_;  // the input's rows in the zone (new rows are all in the zone)
    int iterations_ = 0;
};

std::vector<Vec3> loopPoints(const Region& region) {
    std::vector<Vec3> out;
    for (int v : region.boundaryLoop) out.push_back(region.surface.V.row(v).transpose());
    return out;
}

Remesher::Remesher(const Region& region, const RemeshBandOptions& options)
    : region_(region), o_(options), h_(options.targetEdge), m_(region.surface), poly_(loopPoints(region)),
      tolerance_(kOutlineTolerance * options.targetEdge) {
    const int nV = m_.vertexCount();
    nFIn_ = static_cast<int>(m_.F.size());
    fixed_.assign(static_cast<size_t>(nV), 0);
    onLoop_.assign(static_cast<size_t>(nV), 0);
    openBoundary_.assign(static_cast<size_t>(nV), 0);
    next_.assign(static_cast<size_t>(nV), -1);
    prev_.assign(static_cast<size_t>(nV), -1);
    s_.assign(static_cast<size_t>(nV), 0.0);
    dist_.assign(static_cast<size_t>(nV), 0.0);
    target_.assign(static_cast<size_t>(nV), h_);
    refN_.assign(static_cast<size_t>(nV), Vec3::Zero());
    const auto& loop = region.boundaryLoop;
    const size_t n = loop.size();
    loopSize_ = static_cast<int>(n);
    for (size_t i = 0; i < n; ++i) {
        const auto v = static_cast<size_t>(loop[i]);
        onLoop_[v] = 1;
        next_[v] = loop[(i + 1) % n];
        prev_[v] = loop[(i + n - 1) % n];
        s_[v] = poly_.param(static_cast<int>(i));
    }
    if (options.inputVertexCount >= 0) {
        nIn_ = std::min(options.inputVertexCount, nV);
    } else {
        nIn_ = nV;
        while (nIn_ > 0 && onLoop_[static_cast<size_t>(nIn_ - 1)]) --nIn_;
    }
    corner_.assign(static_cast<size_t>(nV), 0);
    for (size_t i = 0; i < n; ++i)
        if (poly_.turnAngle(static_cast<int>(i)) > kCornerAngle) corner_[static_cast<size_t>(loop[i])] = 1;
    for (int t : region.triangles) m_.inside[static_cast<size_t>(t)] = 1;
    buildZone();
    buildProjection();
}

// The input's edge length beside the outline, outside: the mean of the longest edge of each
// triangle there (the cut's slivers have one edge of the input's length and two short ones);
// fallback when no triangle is outside.
double outlineOutsideEdgeLength(const BandMesh& m, const std::vector<int>& boundaryLoop, double fallback) {
    const auto& F = m.F;
    double sum = 0;
    int count = 0;
    for (int v : boundaryLoop)
        for (int t : m.vt[static_cast<size_t>(v)]) {
            if (m.inside[static_cast<size_t>(t)]) continue;
            const auto& f = F[static_cast<size_t>(t)];
            sum += std::max({m.length(f[0], f[1]), m.length(f[1], f[2]), m.length(f[2], f[0])});
            ++count;
        }
    return count > 0 ? sum / count : fallback;
}

// The zone: the region's triangles and, grown across vertices, every triangle whose corners are
// all within radius of the outline (poly). zone (#F of m, in/out, 0 on entry outside the region)
// is set to 1 for each; returns them in the order reached (the region's first).
std::vector<int> growRemeshZone(const BandMesh& m, const OutlinePolyline& poly, const std::vector<int>& regionTriangles,
                                double radius, std::vector<char>& zone) {
    const auto& F = m.F;
    std::vector<double> d(m.V.size(), -1.0);
    auto distance = [&](int v) {
        auto& x = d[static_cast<size_t>(v)];
        if (x < 0) x = poly.distance(m.V[static_cast<size_t>(v)]);
        return x;
    };
    std::vector<int> queue;
    for (int t : regionTriangles) {
        zone[static_cast<size_t>(t)] = 1;
        queue.push_back(t);
    }
    for (size_t q = 0; q < queue.size(); ++q) {
        const Tri f = F[static_cast<size_t>(queue[q])];
        for (int v : f)
            for (int t : m.vt[static_cast<size_t>(v)]) {
                if (zone[static_cast<size_t>(t)]) continue;
                const auto& g = F[static_cast<size_t>(t)];
                if (distance(g[0]) <= radius && distance(g[1]) <= radius && distance(g[2]) <= radius) {
                    zone[static_cast<size_t>(t)] = 1;
                    queue.push_back(t);
                }
            }
    }
    return queue;
}

// The mean length of the zone's border edges (an edge with a triangle outside m.zone), which
// stay as they are; fallback when the zone has no border.
double zoneBorderEdgeLength(const BandMesh& m, const std::vector<int>& zoneTriangles, double fallback) {
    const auto& F = m.F;
    double borderSum = 0;
    int borderCount = 0;
    for (int t : zoneTriangles) {
        const auto& f = F[static_cast<size_t>(t)];
        for (int k = 0; k < 3; ++k) {
            bool border = false;
            for (int u : m.trianglesWithEdge(f[k], f[(k + 1) % 3])) border = border || !m.zone[static_cast<size_t>(u)];
            if (border) {
                borderSum += m.length(f[k], f[(k + 1) % 3]);
                ++borderCount;
            }
        }
    }
    return borderCount > 0 ? borderSum / borderCount : fallback;
}

// Pins (fixed = kPinned) both ends of every zone edge that touches a triangle outside the zone,
// an open or a non-manifold edge, and flags the open edges' ends in openBoundary (#V each).
void pinZoneBorder(const BandMesh& m, const std::vector<int>& zoneTriangles, std::vector<char>& fixed,
                   std::vector<char>& openBoundary) {
    for (int t : zoneTriangles) {
        const auto& f = m.F[static_cast<size_t>(t)];
        for (int k = 0; k < 3; ++k) {
            const int a = f[k], b = f[(k + 1) % 3];
            const auto tris = m.trianglesWithEdge(a, b);
            bool ok = tris.size() == 2;
            for (int u : tris) ok = ok && m.zone[static_cast<size_t>(u)];
            if (!ok) fixed[static_cast<size_t>(a)] = fixed[static_cast<size_t>(b)] = kPinned;
            if (tris.size() == 1) openBoundary[static_cast<size_t>(a)] = openBoundary[static_cast<size_t>(b)] = 1;
        }
    }
}

// The input surface's unit normal (area-weighted) at every vertex of the zone, added into refN
// (#V, zero on entry for those vertices): the reference the remeshing's normal checks compare to.
void zoneReferenceNormals(const BandMesh& m, const std::vector<int>& zoneTriangles, std::vector<Vec3>& refN) {
    const auto& F = m.F;
    for (int t : zoneTriangles)
        for (int v : F[static_cast<size_t>(t)]) {
            auto& n = refN[static_cast<size_t>(v)];
            const Vec3 a = m.V[static_cast<size_t>(F[static_cast<size_t>(t)][0])],
                       b = m.V[static_cast<size_t>(F[static_cast<size_t>(t)][1])],
                       c = m.V[static_cast<size_t>(F[static_cast<size_t>(t)][2])];
            n += (b - a).cross(c - a);  // area-weighted
        }
    for (int t : zoneTriangles)
        for (int v : F[static_cast<size_t>(t)]) {
            auto& n = refN[static_cast<size_t>(v)];
            if (n.squaredNorm() > 0 && std::abs(n.squaredNorm() - 1.0) > 1e-12) n.normalize();
        }
}

// Holds (fixed = kStill) the zone's scan vertices that moving would fold: where the input's
// normals disagree by more than 30 degrees with refN (a crease or a crumpled patch), and the ring
// around a fold of the scan onto itself (neighbouring triangles facing apart), where closest
// points may land on the other layer. Vertices already fixed keep their kind.
void holdCreasesAndFolds(const BandMesh& m, const std::vector<int>& zoneTriangles, const std::vector<Vec3>& refN,
                         std::vector<char>& fixed) {
    const auto& F = m.F;
    const double creaseCos = std::cos(30.0 * kPi / 180.0);
    for (int t : zoneTriangles)
        for (int v : F[static_cast<size_t>(t)]) {
            const auto i = static_cast<size_t>(v);
            if (fixed[i]) continue;
            for (int u : m.vt[i])
                if (m.normal(u).dot(refN[i]) < creaseCos) fixed[i] = kStill;
        }
    std::vector<int> folded;
    for (int t : zoneTriangles)
        for (int v : F[static_cast<size_t>(t)])
            for (int u : m.vt[static_cast<size_t>(v)])
                if (m.normal(u).dot(m.normal(t)) < 0) folded.push_back(v);
    for (int v : folded)
        for (int x : m.neighbours(v))
            if (!fixed[static_cast<size_t>(x)]) fixed[static_cast<size_t>(x)] = kStill;
}

void Remesher::buildZone() {
    const double inputEdge = outlineOutsideEdgeLength(m_, region_.boundaryLoop, h_);
    ringStart_ = o_.ringWidth + 1.5 * h_;
    zoneRadius_ = o_.ringWidth + 3.0 * h_ + 2.0 * inputEdge;
    const std::vector<int> queue = growRemeshZone(m_, poly_, region_.triangles, zoneRadius_, m_.zone);
    zoneRows_ = queue;
    std::sort(zoneRows_.begin(), zoneRows_.end());
    // The size the zone grades to: its border's edges (they stay), reached a border edge's
    // length before the zone's radius.
    borderEdge_ = std::max(h_, zoneBorderEdgeLength(m_, queue, inputEdge));
    gradeEnd_ = std::max(ringStart_ + h_, zoneRadius_ - borderEdge_);
    pinZoneBorder(m_, queue, fixed_, openBoundary_);
    zoneReferenceNormals(m_, queue, refN_);
    holdCreasesAndFolds(m_, queue, refN_, fixed_);
    for (int t : queue)
        for (int v : m_.F[static_cast<size_t>(t)]) updateVertex(v);
}

void Remesher::buildProjection() {
    std::vector<int> local(m_.V.size(), -1);
    std::vector<Vec3> verts;
    std::vector<Tri> tris;
    for (size_t t = 0; t < m_.F.size(); ++t) {
        if (!m_.zone[t]) continue;
        Tri g{};
        for (int k = 0; k < 3; ++k) {
            int& l = local[static_cast<size_t>(m_.F[t][k])];
            if (l < 0) {
                l = static_cast<int>(verts.size());
                verts.push_back(m_.V[static_cast<size_t>(m_.F[t][k])]);
            }
            g[k] = l;
        }
        tris.push_back(g);
        bvhNormal_.push_back(m_.normal(static_cast<int>(t)));
    }
    TriMesh zone;
    zone.V.resize(static_cast<Eigen::Index>(verts.size()), 3);
    for (size_t i = 0; i < verts.size(); ++i) zone.V.row(static_cast<Eigen::Index>(i)) = verts[i].transpose();
    zone.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
    for (size_t t = 0; t < tris.size(); ++t) zone.F.row(static_cast<Eigen::Index>(t)) << tris[t][0], tris[t][1], tris[t][2];
    bvh_ = TriangleBvh(zone);
}

bool Remesher::projectNear(const Vec3& p, const Vec3& normal, Vec3& position, Vec3& n) const {
    std::tie(position, n) = project(p);
    // A closest point on another sheet (a lip, an ear's fold) or far away is no projection.
    return n.dot(normal) >= 0.5 * normal.norm() && (position - p).norm() <= 0.5 * h_;
}

std::pair<Vec3, Vec3> Remesher::project(const Vec3& p) const {
    const ClosestPoint c = bvh_.closestPoint(p);
    if (c.point.triangle < 0) return {p, Vec3::Zero()};
    return {c.point.position, bvhNormal_[static_cast<size_t>(c.point.triangle)]};
}

void Remesher::addVertex() {
    fixed_.push_back(0);
    corner_.push_back(0);
    onLoop_.push_back(0);
    openBoundary_.push_back(0);
    next_.push_back(-1);
    prev_.push_back(-1);
    s_.push_back(0.0);
    dist_.push_back(0.0);
    target_.push_back(h_);
    refN_.push_back(Vec3::Zero());
}

void Remesher::updateVertex(int v) {
    const auto i = static_cast<size_t>(v);
    bool inside = onLoop_[i] != 0;
    for (int t : m_.vt[i]) inside = inside || m_.inside[static_cast<size_t>(t)];
    dist_[i] = inside ? 0.0 : poly_.distance(m_.V[i]);

    const double g = std::clamp((dist_[i] - ringStart_) / std::max(gradeEnd_ - ringStart_, 1e-300), 0.0, 1.0);
    target_[i] = h_ + g * (borderEdge_ - h_);
}

bool Remesher::zoneEdge(int a, int b, std::vector<int>& tris) const {
    tris = m_.trianglesWithEdge(a, b);
    return tris.size() == 2 && m_.zone[static_cast<size_t>(tris[0])] && m_.zone[static_cast<size_t>(tris[1])];
}

double Remesher::evaluate(const std::vector<Tri>& tris, int moved, const Vec3& p) const {
    double worst = kPi;
    const double minArea2 = 1e-12 * h_ * h_;
    for (const Tri& f : tris) {
        std::array<Vec3, 3> x;
        Vec3 ref = Vec3::Zero();
        for (int k = 0; k < 3; ++k) {
            x[static_cast<size_t>(k)] = f[k] == moved ? p : m_.V[static_cast<size_t>(f[k])];
            ref += refN_[static_cast<size_t>(f[k])];
        }
        const Vec3 n = (x[1] - x[0]).cross(x[2] - x[0]);
        const double len = n.norm();
        if (!(len > minArea2)) return -1.0;
        if (n.dot(ref) < 0.5 * len * ref.norm()) return -1.0;
        worst = std::min(worst, detail::minAngle(x[0], x[1], x[2]));
    }
    return worst;
}

double Remesher::distanceTo(const std::vector<Tri>& tris, const Vec3& p) const {
    double best = std::numeric_limits<double>::infinity();
    for (const Tri& f : tris) {
        const Vec3& a = m_.V[static_cast<size_t>(f[0])];
        const Vec3& b = m_.V[static_cast<size_t>(f[1])];
        const Vec3& c = m_.V[static_cast<size_t>(f[2])];
        const Vec3 w = detail::closestPointBarycentric(p, a, b, c);
        best = std::min(best, (p - (w[0] * a + w[1] * b + w[2] * c)).norm());
    }
    return best;
}

std::vector<Tri> Remesher::fan(int v) const {
    std::vector<Tri> out;
    for (int t : m_.vt[static_cast<size_t>(v)]) out.push_back(m_.F[static_cast<size_t>(t)]);
    return out;
}

double Remesher::fanMin(int v) const {
    double worst = kPi;
    for (int t : m_.vt[static_cast<size_t>(v)]) worst = std::min(worst, m_.minAngle(t));
    return worst;
}

bool Remesher::trySplit(int a, int b) {
    std::vector<int> tris;
    if (!zoneEdge(a, b, tris)) return false;
    const bool loopEdge = isLoopEdge(a, b);
    Vec3 p, n;
    double s = 0;
    if (loopEdge) {
        const int first = next_[static_cast<size_t>(a)] == b ? a : b, second = first == a ? b : a;
        s = s_[static_cast<size_t>(first)] +
            0.5 * poly_.forward(s_[static_cast<size_t>(first)], s_[static_cast<size_t>(second)]);
        if (s >= poly_.length()) s -= poly_.length();
        p = poly_.at(s);
        n = project(p).second;
    } else if (!projectNear(0.5 * (m_.V[static_cast<size_t>(a)] + m_.V[static_cast<size_t>(b)]),
                            refN_[static_cast<size_t>(a)] + refN_[static_cast<size_t>(b)], p, n)) {
        return false;
    }
    double before = kPi;
    for (int t : tris) before = std::min(before, m_.minAngle(t));
    // The four new triangles, checked before the split.
    std::vector<Tri> pieces;
    const int x = m_.vertexCount();
    for (int t : tris) {
        const Tri f = m_.F[static_cast<size_t>(t)];
        int k = 0;
        while (!((f[k] == a && f[(k + 1) % 3] == b) || (f[k] == b && f[(k + 1) % 3] == a))) ++k;
        pieces.push_back({f[k], x, f[(k + 2) % 3]});
        pieces.push_back({x, f[(k + 1) % 3], f[(k + 2) % 3]});
    }
    addVertex();
    m_.V.push_back(p);  // temporarily, for evaluate()
    refN_[static_cast<size_t>(x)] = n;
    const double q = evaluate(pieces, -1, p);
    m_.V.pop_back();
    if (q < 0.5 * std::min(before, kSmoothFloor)) {
        fixed_.pop_back();
        corner_.pop_back();
        onLoop_.pop_back();
        openBoundary_.pop_back();
        next_.pop_back();
        prev_.pop_back();
        s_.pop_back();
        dist_.pop_back();
        target_.pop_back();
        refN_.pop_back();
        return false;
    }
    m_.splitEdge(a, b, p);
    if (loopEdge) {
        const int first = next_[static_cast<size_t>(a)] == b ? a : b, second = first == a ? b : a;
        const auto i = static_cast<size_t>(x);
        onLoop_[i] = 1;
        s_[i] = s;
        next_[i] = second;
        prev_[i] = first;
        next_[static_cast<size_t>(first)] = x;
        prev_[static_cast<size_t>(second)] = x;
        ++loopSize_;
    }
    updateVertex(x);
    return true;
}

bool Remesher::tryCollapse(int from, int to, double maxLengthFactor, double floor) {
    const auto fi = static_cast<size_t>(from);
    if (fixed_[fi] == kPinned || m_.gone[fi] || openBoundary_[fi]) return false;
    if (from < nIn_ && !(target_[fi] <= 1.0001 * h_)) return false;  // a scan vertex goes only in the band
    std::vector<int> tris;
    if (!zoneEdge(from, to, tris)) return false;
    if (onLoop_[fi]) {
        if (!isLoopEdge(from, to) || loopSize_ <= 3) return false;
        const int other = next_[fi] == to ? prev_[fi] : next_[fi];
        const double dev = next_[fi] == to ? poly_.chordDeviation(s_[static_cast<size_t>(other)], s_[static_cast<size_t>(to)])
                                           : poly_.chordDeviation(s_[static_cast<size_t>(to)], s_[static_cast<size_t>(other)]);
        if (dev > tolerance_) return false;
    }
    const auto nf = m_.neighbours(from), nt = m_.neighbours(to);
    std::vector<int> common;
    std::set_intersection(nf.begin(), nf.end(), nt.begin(), nt.end(), std::back_inserter(common));
    if (common.size() != 2) return false;
    const Vec3& pt = m_.V[static_cast<size_t>(to)];
    for (int x : nf)
        if (x != to && (m_.V[static_cast<size_t>(x)] - pt).norm() > maxLengthFactor * edgeTarget(x, to)) return false;
    std::vector<Tri> changed;
    double before = kPi;
    for (int t : m_.vt[fi]) {
        before = std::min(before, m_.minAngle(t));
        Tri f = m_.F[static_cast<size_t>(t)];
        if (f[0] == to || f[1] == to || f[2] == to) continue;
        for (int& x : f)
            if (x == from) x = to;
        changed.push_back(f);
    }
    const double after = evaluate(changed, -1, Vec3::Zero());
    if (after < 0) return false;
    if (floor >= 0 ? after < std::min(floor, kPi) : after < std::min(before, kSmoothFloor)) return false;
    if (from < nIn_ && distanceTo(changed, m_.V[fi]) > tolerance_) return false;  // the scan's shape stays
    m_.collapse(from, to);
    if (onLoop_[fi]) {
        const int p = prev_[fi], n = next_[fi];
        next_[static_cast<size_t>(p)] = n;
        prev_[static_cast<size_t>(n)] = p;
        onLoop_[fi] = 0;
        --loopSize_;
    }
    return true;
}

bool Remesher::tryFlip(int a, int b, bool valenceMode) {
    if (isLoopEdge(a, b)) return false;
    std::vector<int> tris;
    if (!zoneEdge(a, b, tris)) return false;
    int t1 = tris[0], t2 = tris[1];
    {
        const auto& f = m_.F[static_cast<size_t>(t1)];
        int k = 0;
        while (f[k] != a) ++k;
        if (f[(k + 1) % 3] != b) std::swap(t1, t2);
    }
    const int c = m_.opposite(t1, a, b), d = m_.opposite(t2, a, b);
    if (c == d || !m_.trianglesWithEdge(c, d).empty()) return false;
    const double cd = m_.length(c, d);
    if (cd > (valenceMode ? 4.0 / 3.0 : 1.45) * edgeTarget(c, d)) return false;
    const std::vector<Tri> now = {{c, a, d}, {d, b, c}};
    const double after = evaluate(now, -1, Vec3::Zero());
    if (after < 0) return false;
    if (m_.normal(t1).dot(m_.normal(t2)) < 0.7) return false;  // a crease: keep it
    const Vec3 n1 = (m_.V[static_cast<size_t>(a)] - m_.V[static_cast<size_t>(c)]).cross(m_.V[static_cast<size_t>(d)] - m_.V[static_cast<size_t>(c)]);
    const Vec3 n2 = (m_.V[static_cast<size_t>(b)] - m_.V[static_cast<size_t>(d)]).cross(m_.V[static_cast<size_t>(c)] - m_.V[static_cast<size_t>(d)]);
    if (n1.normalized().dot(n2.normalized()) < 0.7) return false;
    const double before = std::min(m_.minAngle(t1), m_.minAngle(t2));
    if (valenceMode) {
        auto deviation = [&](int v, int change) {
            const auto i = static_cast<size_t>(v);
            const int valence = static_cast<int>(m_.vt[i].size()) + (openBoundary_[i] ? 1 : 0) + change;
            const int ideal = openBoundary_[i] ? 4 : 6;
            return (valence - ideal) * (valence - ideal);
        };
        const int was = deviation(a, 0) + deviation(b, 0) + deviation(c, 0) + deviation(d, 0);
        const int will = deviation(a, -1) + deviation(b, -1) + deviation(c, 1) + deviation(d, 1);
        if (will >= was) return false;
        if (after < std::min(before, kSmoothFloor)) return false;
    } else if (!(after > before + 1e-9)) {
        return false;
    }
    m_.flip(a, b);
    return true;
}

bool Remesher::moveVertex(int v, const Vec3& p, const Vec3& n, double s, double minAllowed) {
    const auto i = static_cast<size_t>(v);
    // The scan's own vertices move only in the band (region + ring): in the grading margin the
    // mesh is coarser, and a moved scan vertex would cut its facets' corners (Hausdorff).
    if (v < nIn_ && target_[i] > 1.0001 * h_) return false;
    const Vec3 oldN = refN_[i];
    if (n.squaredNorm() > 0) refN_[i] = n;
    const double after = evaluate(fan(v), v, p);
    if (after < 0 || after < minAllowed) {
        refN_[i] = oldN;
        return false;
    }
    const double bound = dist_[i] + (p - m_.V[i]).norm() + 1e-12 * h_;  // distance is 1-Lipschitz
    const bool wasOutside = dist_[i] > 0;
    m_.V[i] = p;
    s_[i] = s;
    if (wasOutside && !onLoop_[i]) {
        dist_[i] = poly_.distance(p, bound);
        const double g = std::clamp((dist_[i] - ringStart_) / std::max(gradeEnd_ - ringStart_, 1e-300), 0.0, 1.0);
        target_[i] = h_ + g * (borderEdge_ - h_);
    } else {
        updateVertex(v);
    }
    return true;
}

bool Remesher::trySmooth(int v) {
    const auto i = static_cast<size_t>(v);
    if (fixed_[i] || corner_[i] || m_.gone[i] || m_.vt[i].empty()) return false;
    const double floor = std::min(fanMin(v), kSmoothFloor);
    if (onLoop_[i]) {
        const int p = prev_[i], n = next_[i];
        double s = s_[static_cast<size_t>(p)] + 0.5 * poly_.forward(s_[static_cast<size_t>(p)], s_[static_cast<size_t>(n)]);
        if (s >= poly_.length()) s -= poly_.length();
        if (poly_.chordDeviation(s_[static_cast<size_t>(p)], s) > tolerance_ ||
            poly_.chordDeviation(s, s_[static_cast<size_t>(n)]) > tolerance_)
            return false;
        const Vec3 q = poly_.at(s);
        return moveVertex(v, q, project(q).second, s, floor);
    }
    Vec3 centre = Vec3::Zero();
    const auto nb = m_.neighbours(v);
    for (int x : nb) centre += m_.V[static_cast<size_t>(x)];
    centre /= static_cast<double>(nb.size());
    const Vec3& nrm = refN_[i];
    Vec3 d = centre - m_.V[i];
    d -= nrm * nrm.dot(d);
    Vec3 q, qn;
    if (!projectNear(m_.V[i] + 0.8 * d, nrm, q, qn)) return false;
    return moveVertex(v, q, qn, 0.0, floor);
}

bool Remesher::tryImprove(int v) {
    const auto i = static_cast<size_t>(v);
    if (fixed_[i] || corner_[i] || m_.gone[i] || m_.vt[i].empty()) return false;
    const auto nb = m_.neighbours(v);
    // The fan's min angle, less a penalty for edges outside [0.55, 1.45] of the target (about a
    // degree for 1% of the target), or -inf when a triangle would degenerate or turn over.
    auto score = [&](const Vec3& p, const Vec3& n) {
        const Vec3 oldN = refN_[i];
        refN_[i] = n;
        const double angle = evaluate(fan(v), v, p);
        refN_[i] = oldN;
        if (angle < 0) return -std::numeric_limits<double>::infinity();
        double violation = 0;
        for (int x : nb) {
            const double l = (m_.V[static_cast<size_t>(x)] - p).norm(), t = edgeTarget(x, v);
            violation += std::max(0.0, 0.55 * t - l) + std::max(0.0, l - 1.45 * t);
        }
        return angle - 2.0 * violation / h_;
    };
    double best = score(m_.V[i], refN_[i]);
    bool moved = false;
    for (double step = 0.2 * h_; step > 0.01 * h_; step *= 0.5) {
        bool improved = true;
        for (int round = 0; improved && round < 6; ++round) {
            improved = false;
            if (onLoop_[i]) {
                for (double sign : {-1.0, 1.0}) {
                    const int p = prev_[i], n = next_[i];
                    const double lo = poly_.forward(s_[static_cast<size_t>(p)], s_[i]);
                    const double hi = poly_.forward(s_[i], s_[static_cast<size_t>(n)]);
                    if ((sign < 0 && step >= lo) || (sign > 0 && step >= hi)) continue;
                    double s = s_[i] + sign * step;
                    if (s < 0) s += poly_.length();
                    if (s >= poly_.length()) s -= poly_.length();
                    if (poly_.chordDeviation(s_[static_cast<size_t>(p)], s) > tolerance_ ||
                        poly_.chordDeviation(s, s_[static_cast<size_t>(n)]) > tolerance_)
                        continue;
                    const Vec3 q = poly_.at(s);
                    const Vec3 qn = project(q).second;
                    const double sc = score(q, qn);
                    if (sc > best + 1e-9 && moveVertex(v, q, qn, s, 0.0)) {
                        best = sc;
                        improved = moved = true;
                        break;
                    }
                }
                continue;
            }
            // The 8 directions are scored in the tangent plane (a step of at most h/5 is off the
            // surface by far less than it moves); only the best one is projected and re-scored.
            const Vec3 n = refN_[i];
            const Vec3 u = n.unitOrthogonal(), w = n.cross(u);
            double bestGuess = best;
            Vec3 guess = Vec3::Zero();
            for (int k = 0; k < 8; ++k) {
                const double angle = 2 * kPi * k / 8;
                const Vec3 q = m_.V[i] + step * (std::cos(angle) * u + std::sin(angle) * w);
                const double sc = score(q, n);
                if (sc > bestGuess + 1e-9) {
                    bestGuess = sc;
                    guess = q;
                }
            }
            if (!(bestGuess > best + 1e-9)) continue;
            Vec3 q, qn;
            if (!projectNear(guess, n, q, qn)) continue;
            const double sc = score(q, qn);
            if (sc > best + 1e-9 && moveVertex(v, q, qn, 0.0, 0.0)) {
                best = sc;
                improved = moved = true;
            }
        }
    }
    return moved;
}

// Positions in lexicographic order: the passes visit edges and vertices by where they are, not
// by their numbers, so that the same surface numbered differently (an open copy of a scan, with
// its triangles renumbered) is remeshed alike.
bool before(const Vec3& a, const Vec3& b) {
    if (a.x() != b.x()) return a.x() < b.x();
    if (a.y() != b.y()) return a.y() < b.y();
    return a.z() < b.z();
}

std::vector<std::pair<int, int>> Remesher::zoneEdges(const std::function<bool(int, int)>& keep) const {
    // Each interior edge once, from the triangle that runs along it from the lower index (the
    // other runs the other way); in the order of their midpoints (see before()).
    std::vector<std::pair<int, int>> edges;
    edges.reserve(3 * zoneRows_.size());
    auto add = [&](size_t t) {
        if (m_.dead[t]) return;
        for (int k = 0; k < 3; ++k) {
            const int a = m_.F[t][k], b = m_.F[t][(k + 1) % 3];
            if (a < b && (!keep || keep(a, b))) edges.push_back({a, b});
        }
    };
    for (int t : zoneRows_) add(static_cast<size_t>(t));
    for (size_t t = static_cast<size_t>(nFIn_); t < m_.F.size(); ++t) add(t);
    std::vector<std::pair<Vec3, std::pair<int, int>>> keyed;
    keyed.reserve(edges.size());
    for (const auto& e : edges)
        keyed.push_back({m_.V[static_cast<size_t>(e.first)] + m_.V[static_cast<size_t>(e.second)], e});
    std::sort(keyed.begin(), keyed.end(), [](const auto& x, const auto& y) { return before(x.first, y.first); });
    for (size_t k = 0; k < edges.size(); ++k) {
        auto [a, b] = keyed[k].second;  // and each edge from its lower position (collapses try a into b first)
        if (before(m_.V[static_cast<size_t>(b)], m_.V[static_cast<size_t>(a)])) std::swap(a, b);
        edges[k] = {a, b};
    }
    return edges;
}

int Remesher::splitPass() {
    int total = 0;
    // A split moves no vertex that was there, so an edge too short now stays so for the sweep:
    // only the long ones are sorted (most sweeps find a few).
    auto isLong = [this](int a, int b) { return m_.length(a, b) > 4.0 / 3.0 * edgeTarget(a, b); };
    for (int sub = 0; sub < 10; ++sub) {
        int count = 0;
        for (const auto& [a, b] : zoneEdges(isLong))
            if (isLong(a, b) && trySplit(a, b)) ++count;
        total += count;
        if (count == 0) break;
    }
    return total;
}

int Remesher::collapsePass() {
    // A collapse moves no vertex either (the one that goes leaves, its edges with it), so the
    // short edges at the start are the only ones that can be short during the sweep.
    auto isShort = [this](int a, int b) { return m_.length(a, b) < 0.8 * edgeTarget(a, b); };
    int count = 0;
    for (const auto& [a, b] : zoneEdges(isShort)) {
        if (m_.gone[static_cast<size_t>(a)] || m_.gone[static_cast<size_t>(b)]) continue;
        if (!isShort(a, b)) continue;
        if (tryCollapse(a, b, 4.0 / 3.0, -1.0) || tryCollapse(b, a, 4.0 / 3.0, -1.0)) ++count;
    }
    return count;
}

int Remesher::flipPass(bool valenceMode) {
    int total = 0;
    for (int sweep = 0; sweep < 3; ++sweep) {
        int count = 0;
        for (const auto& [a, b] : zoneEdges())
            if (tryFlip(a, b, valenceMode)) ++count;
        total += count;
        if (count == 0 || valenceMode) break;
    }
    return total;
}

void Remesher::smoothPass() {
    std::vector<int> order;
    for (int v = 0; v < m_.vertexCount(); ++v) {
        const auto i = static_cast<size_t>(v);
        if (m_.gone[i] || fixed_[i] || m_.vt[i].empty()) continue;
        if (m_.zone[static_cast<size_t>(m_.vt[i][0])]) order.push_back(v);
    }
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return before(m_.V[static_cast<size_t>(a)], m_.V[static_cast<size_t>(b)]); });
    for (int v : order) trySmooth(v);
}

bool Remesher::lengthBad(int t) const {
    const Tri& f = m_.F[static_cast<size_t>(t)];
    for (int k = 0; k < 3; ++k) {
        const double l = m_.length(f[k], f[(k + 1) % 3]), target = edgeTarget(f[k], f[(k + 1) % 3]);
        if (l < 0.52 * target || l > 1.48 * target) return true;
    }
    return false;
}

int Remesher::qualityRound() {
    flipPass(false);
    // The band must reach the goal; the grading margin, where the fixed border's long edges
    // meet short ones, only three quarters of it.
    auto goalOf = [&](int t) {
        const Tri& f = m_.F[static_cast<size_t>(t)];
        const double g = o_.minAngleDeg * kPi / 180.0;
        for (int v : f)
            if (target_[static_cast<size_t>(v)] > 1.0001 * h_) return 0.75 * g;
        return g;
    };
    auto isBad = [&](int t) { return m_.minAngle(t) < goalOf(t) || lengthBad(t); };
    std::vector<std::pair<double, int>> bad;
    forZoneRows([&](int t) {
        if (isBad(t)) bad.push_back({m_.minAngle(t), t});
    });
    std::sort(bad.begin(), bad.end());
    std::vector<int> tried;  // each vertex is moved at most once a round
    for (const auto& [angle, t] : bad) {
        (void)angle;
        if (m_.dead[static_cast<size_t>(t)] || !isBad(t)) continue;
        const Tri f = m_.F[static_cast<size_t>(t)];
        // The shortest edge first: a sliver's short edge is the one to remove.
        std::array<int, 3> order = {0, 1, 2};
        std::sort(order.begin(), order.end(), [&](int x, int y) {
            return m_.length(f[x], f[(x + 1) % 3]) < m_.length(f[y], f[(y + 1) % 3]);
        });
        const int a = f[order[0]], b = f[(order[0] + 1) % 3];
        const bool sliver = m_.minAngle(t) < goalOf(t);
        const double floor = sliver ? m_.minAngle(t) + 1e-9 : goalOf(t);
        if (m_.length(a, b) < edgeTarget(a, b) && (tryCollapse(a, b, 1.45, floor) || tryCollapse(b, a, 1.45, floor))) continue;
        for (int v : f) {
            if (std::find(tried.begin(), tried.end(), v) != tried.end()) continue;
            tried.push_back(v);
            if (tryImprove(v) && !isBad(t)) break;
        }
    }
    int left = 0;
    forZoneRows([&](int t) { left += isBad(t) ? 1 : 0; });
    return left;
}

Region Remesher::run(RemeshBandStats* stats) {
    const bool debug = std::getenv("PLANNER_REMESH_DEBUG") != nullptr;
    auto clock = std::clock();
    auto lap = [&](const char* what) {
        if (!debug) return;
        const std::clock_t now = std::clock();
        std::fprintf(stderr, "remeshBand %s: %.1f ms CPU\n", what, 1000.0 * static_cast<double>(now - clock) / CLOCKS_PER_SEC);
        clock = now;
    };
    for (int it = 0; it < kRemeshIterations; ++it) {
        ++iterations_;
        splitPass();
        lap("split");
        collapsePass();
        lap("collapse");
        flipPass(true);
        lap("flip");
        smoothPass();
        lap("smooth");
    }
    int left = -1;
    for (int round = 0; round < kQualityRounds; ++round) {
        ++iterations_;
        const int now = qualityRound();
        lap("quality round");
        if (now == 0 || (left >= 0 && now >= left)) break;  // done, or stuck on what cannot move
        left = now;
    }
    flipPass(false);
    if (debug) debugReport();
    Region out = assemble(stats);
    lap("assemble");
    return out;
}

// The output's vertex numbering: the scan's vertices (index < inputVertexCount) keep their
// index, the appended ones still used by a live triangle of m are renumbered in order; -1 for
// the rest. index #V of m; count (out) is the output's #V.
std::vector<int> assembledVertexIndex(const BandMesh& m, int inputVertexCount, int& count) {
    std::vector<int> index(m.V.size(), -1);
    std::vector<char> used(m.V.size(), 0);
    for (size_t t = 0; t < m.F.size(); ++t)
        if (!m.dead[t])
            for (int v : m.F[t]) used[static_cast<size_t>(v)] = 1;
    count = 0;
    for (size_t v = 0; v < m.V.size(); ++v)
        if (static_cast<int>(v) < inputVertexCount || used[v]) index[v] = count++;
    return index;
}

// The output's triangle rows, as triangles of m in output order: a dead input row (index <
// inputTriangleCount) takes a new triangle, so the rows outside the zone keep their index as
// long as the zone did not lose triangles; new triangles left over come last.
std::vector<int> assembledTriangleRows(const BandMesh& m, int inputTriangleCount) {
    std::vector<int> newRows, rows;
    for (size_t t = 0; t < m.F.size(); ++t)
        if (static_cast<int>(t) >= inputTriangleCount && !m.dead[t]) newRows.push_back(static_cast<int>(t));
    size_t next = 0;
    for (int t = 0; t < inputTriangleCount; ++t) {
        if (!m.dead[static_cast<size_t>(t)])
            rows.push_back(t);
        else if (next < newRows.size())
            rows.push_back(newRows[next++]);
    }
    for (; next < newRows.size(); ++next) rows.push_back(newRows[next]);
    return rows;
}

// The remeshed zone's quality: angles and edge lengths over the band (region + ring of
// o.ringWidth around the outline poly), the grading's angles beyond it, and how far the outline
// (loop, vertices of m in order; s their arc-length parameters, #V of m) strays from the input's.
// rows as assembledTriangleRows; h the target edge, for the debug line only.
RemeshBandStats remeshBandQuality(const BandMesh& m, const OutlinePolyline& poly, const RemeshBandOptions& o,
                                  const std::vector<int>& rows, const std::vector<int>& loop,
                                  const std::vector<double>& s, int iterations, double h) {
    RemeshBandStats st;
    st.iterations = iterations;
    st.minAngleDeg = st.transitionMinAngleDeg = st.insideMinAngleDeg = 180.0;
    st.minEdge = std::numeric_limits<double>::infinity();
    st.maxEdge = 0.0;
    const double goal = o.minAngleDeg;
    for (size_t r = 0; r < rows.size(); ++r) {
        const auto t = static_cast<size_t>(rows[r]);
        if (!m.zone[t]) continue;
        ++st.zoneTriangles;
        const Tri& f = m.F[t];
        const Vec3 a = m.V[static_cast<size_t>(f[0])], b = m.V[static_cast<size_t>(f[1])], c = m.V[static_cast<size_t>(f[2])];
        const double angle = detail::minAngle(a, b, c) * 180.0 / kPi;
        const bool band = m.inside[t] || poly.distance((a + b + c) / 3.0) <= o.ringWidth;
        if (!band) {
            st.transitionMinAngleDeg = std::min(st.transitionMinAngleDeg, angle);
            continue;
        }
        st.minAngleDeg = std::min(st.minAngleDeg, angle);
        if (m.inside[t]) st.insideMinAngleDeg = std::min(st.insideMinAngleDeg, angle);
        if (angle < goal) ++st.badTriangles;
        for (int k = 0; k < 3; ++k) {
            const double l = m.length(f[k], f[(k + 1) % 3]);
            st.minEdge = std::min(st.minEdge, l);
            st.maxEdge = std::max(st.maxEdge, l);
        }
    }
    for (size_t i = 0; i < loop.size(); ++i) {
        const int a = loop[i], b = loop[(i + 1) % loop.size()];
        st.outlineDeviation = std::max({st.outlineDeviation, poly.distance(m.V[static_cast<size_t>(a)]),
                                        poly.chordDeviation(s[static_cast<size_t>(a)], s[static_cast<size_t>(b)])});
    }
    if (std::getenv("PLANNER_REMESH_DEBUG") != nullptr)
        std::fprintf(stderr, "remeshBand stats: min angle %.2f (inside %.2f, grading %.2f), %d below goal, edges %.3f..%.3f h\n",
                     st.minAngleDeg, st.insideMinAngleDeg, st.transitionMinAngleDeg, st.badTriangles, st.minEdge / h,
                     st.maxEdge / h);
    return st;
}

Region Remesher::assemble(RemeshBandStats* stats) const {
    int count = 0;
    const std::vector<int> index = assembledVertexIndex(m_, nIn_, count);
    const std::vector<int> rows = assembledTriangleRows(m_, nFIn_);

    Region out;
    out.edgePathSegments = region_.edgePathSegments;
    out.curve = region_.curve;
    out.spanningArea = region_.spanningArea;
    out.surface.V.resize(count, 3);
    for (size_t v = 0; v < m_.V.size(); ++v)
        if (index[v] >= 0) out.surface.V.row(index[v]) = m_.V[v].transpose();
    out.surface.F.resize(static_cast<Eigen::Index>(rows.size()), 3);
    for (size_t r = 0; r < rows.size(); ++r) {
        const auto t = static_cast<size_t>(rows[r]);
        for (int k = 0; k < 3; ++k) out.surface.F(static_cast<Eigen::Index>(r), k) = index[static_cast<size_t>(m_.F[t][k])];
        if (m_.inside[t]) out.triangles.push_back(static_cast<int>(r));
    }
    std::vector<int> vertices;
    for (int t : out.triangles) {
        const auto f = out.surface.F.row(t);
        const Vec3 a = out.surface.V.row(f(0)), b = out.surface.V.row(f(1)), c = out.surface.V.row(f(2));
        out.area += 0.5 * (b - a).cross(c - a).norm();
        for (int k = 0; k < 3; ++k) vertices.push_back(f(k));
    }
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    out.vertices = std::move(vertices);
    int start = -1;
    for (int v : region_.boundaryLoop)
        if (onLoop_[static_cast<size_t>(v)]) {
            start = v;
            break;
        }
    std::vector<int> loopOld;
    for (int v = start, guard = 0; v >= 0 && guard <= loopSize_; ++guard) {
        loopOld.push_back(v);
        out.boundaryLoop.push_back(index[static_cast<size_t>(v)]);
        v = next_[static_cast<size_t>(v)];
        if (v == start) break;
    }
    out.fixed = out.boundaryLoop;
    std::sort(out.fixed.begin(), out.fixed.end());

    if (stats != nullptr) *stats = remeshBandQuality(m_, poly_, o_, rows, loopOld, s_, iterations_, h_);
    return out;
}

void Remesher::debugReport() const {
    for (size_t i = 0; i < region_.boundaryLoop.size(); ++i) {
        const int v = region_.boundaryLoop[i];
        if (!corner_[static_cast<size_t>(v)]) continue;
        for (int k = -3; k <= 3; ++k) {
            const size_t j = (i + region_.boundaryLoop.size() + static_cast<size_t>(k)) % region_.boundaryLoop.size();
            const Vec3 p = region_.surface.V.row(region_.boundaryLoop[j]).transpose();
            std::fprintf(stderr, "corner %d: %+d v%d turn %.1f at (%.5g %.5g %.5g)\n", v, k, region_.boundaryLoop[j],
                         poly_.turnAngle(static_cast<int>(j)) * 180 / kPi, p.x(), p.y(), p.z());
        }
    }
    auto describe = [&](int v) {
        const auto i = static_cast<size_t>(v);
        std::fprintf(stderr, "  v%d %s%s%s%s%s dist %.3f target %.3f at (%.4f %.4f %.4f)\n", v, v < nIn_ ? "scan " : "appended ",
                     onLoop_[i] ? "loop " : "", corner_[i] ? "corner " : "",
                     fixed_[i] == kPinned ? "pinned " : fixed_[i] ? "still " : "", openBoundary_[i] ? "open " : "",
                     dist_[i] / h_, target_[i] / h_, m_.V[i].x(), m_.V[i].y(), m_.V[i].z());
    };
    forZoneRows([&](int t) {
        const Tri& f = m_.F[static_cast<size_t>(t)];
        double shortest = 1e300;
        for (int k = 0; k < 3; ++k) shortest = std::min(shortest, m_.length(f[k], f[(k + 1) % 3]));
        const double a = m_.minAngle(t) * 180 / kPi;
        if (a < o_.minAngleDeg || shortest < 0.5 * h_) {
            std::fprintf(stderr, "triangle %d min angle %.2f shortest %.3f h inside %d\n", t, a, shortest / h_,
                         m_.inside[static_cast<size_t>(t)]);
            for (int v : f) describe(v);
        }
    });
}

}  // namespace

Region remeshBand(const Region& region, const RemeshBandOptions& options, RemeshBandStats* stats) {
    if (!(options.targetEdge > 0.0) || !std::isfinite(options.targetEdge))
        throw std::invalid_argument("remeshBand: the target edge length must be positive");
    if (!(options.ringWidth >= 0.0) || !std::isfinite(options.ringWidth))
        throw std::invalid_argument("remeshBand: the ring width must not be negative");
    if (region.boundaryLoop.size() < 3) throw std::invalid_argument("remeshBand: the region has no boundary loop");
    const auto start = std::chrono::steady_clock::now();
    Remesher remesher(region, options);
    if (std::getenv("PLANNER_REMESH_DEBUG") != nullptr)
        std::fprintf(stderr, "remeshBand setup: %.1f ms\n",
                     std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    return remesher.run(stats);
}

}  // namespace planner::geometry

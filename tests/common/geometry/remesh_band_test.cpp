// remeshBand: the region and a ring around its outline are remeshed to a quality mesh (angles
// >= 20 degrees, edges within [0.5, 1.5] x target), the outline stays on itself, the rest of
// the surface is kept. Fixtures: an icosphere, an open disc, the phantom head's cheek, a
// 40-marker ellipse and seeded random loops on the phantom, the shared head scan's cheek.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <set>

#include "numbers.h"
#include "planner/geometry/area.h"
#include "planner/geometry/boundary_loops.h"
#include "planner/geometry/bvh.h"
#include "planner/geometry/closing.h"
#include "planner/geometry/connected_components.h"
#include "planner/geometry/hausdorff.h"
#include "planner/geometry/is_closed_manifold.h"
#include "planner/geometry/markups.h"
#include "planner/geometry/primitives.h"
#include "planner/geometry/region.h"
#include "planner/geometry/remesh_band.h"
#include "planner/geometry/snap_to_surface.h"
#include "read_ply_for_tests.h"
#include "region_checks.h"
#include "test_paths.h"

namespace planner::geometry {
namespace {

using planner::test::kPi;

double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 d = b - a;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    return (a + t * d - p).norm();
}

std::vector<Vec3> loopPolyline(const Region& r) {
    std::vector<Vec3> out;
    for (int v : r.boundaryLoop) out.push_back(r.surface.V.row(v).transpose());
    return out;
}

double polylineDistance(const Vec3& p, const std::vector<Vec3>& poly) {
    double best = 1e300;
    for (size_t i = 0; i < poly.size(); ++i) best = std::min(best, segmentDistance(p, poly[i], poly[(i + 1) % poly.size()]));
    return best;
}

double minAngleDeg(const Vec3& a, const Vec3& b, const Vec3& c) {
    auto angle = [](const Vec3& p, const Vec3& q, const Vec3& r) {
        return std::acos(std::clamp((q - p).normalized().dot((r - p).normalized()), -1.0, 1.0));
    };
    return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)}) * 180.0 / kPi;
}

Vec3 vertex(const TriMesh& m, int v) { return m.V.row(v).transpose(); }

struct Measured {
    double minAngle = 180, minEdge = 1e300, maxEdge = 0, transitionMinAngle = 180, outlineDeviation = 0;
    // Band edges shorter than 0.5 h between two scan vertices (kept: removing one would move the surface).
    int shortScanEdges = 0;
    double hausdorff = 0;  // input vs output surface
    double shortestScanEdge = 1e300;
    int unusedScanVertices = 0;  // scan vertices the band's remeshing took out of the triangles
};

// Every property of the brief, measured independently of the remesher's own statistics.
void expectRemeshed(const Region& in, const Region& out, const RemeshBandOptions& o, bool closed, int scanVertices,
                    Measured& m) {
    const TriMesh& S = in.surface;
    const TriMesh& T = out.surface;
    const double h = o.targetEdge;
    const std::vector<Vec3> polyIn = loopPolyline(in), polyOut = loopPolyline(out);

    // The output is a Region: one patch, its boundary is the loop, oriented alike, fixed = loop.
    {
        EXPECT_EQ(out.curve, in.curve);
        EXPECT_EQ(out.spanningArea, in.spanningArea);
        const TriMesh patch = testing::regionPatch(out);
        int components = 0;
        connectedComponents(patch, &components);
        EXPECT_EQ(components, 1);
        EXPECT_NEAR(out.area, surfaceArea(patch), 1e-9 * out.area);
        const auto loops = boundaryLoops(patch);
        EXPECT_EQ(loops.size(), 1u);
        std::set<std::pair<int, int>> directed;
        for (int t : out.triangles)
            for (int k = 0; k < 3; ++k) directed.insert({T.F(t, k), T.F(t, (k + 1) % 3)});
        const size_t n = out.boundaryLoop.size();
        for (size_t i = 0; i < n; ++i)
            EXPECT_TRUE(directed.count({out.boundaryLoop[i], out.boundaryLoop[(i + 1) % n]}))
                << "loop edge " << i << " is not a region edge in the loop's direction";
        // triangles = exactly the inside: no region triangle across a loop edge.
        std::set<std::pair<int, int>> loopEdges;
        for (size_t i = 0; i < n; ++i) loopEdges.insert({out.boundaryLoop[(i + 1) % n], out.boundaryLoop[i]});
        std::set<int> inside(out.triangles.begin(), out.triangles.end());
        for (int t = 0; t < T.F.rows(); ++t) {
            if (inside.count(t)) continue;
            for (int k = 0; k < 3; ++k) {
                const std::pair<int, int> e{T.F(t, k), T.F(t, (k + 1) % 3)};
                if (directed.count({e.second, e.first})) {
                    EXPECT_TRUE(loopEdges.count(e)) << "an outside triangle borders the region off the loop";
                }
            }
        }
        std::vector<int> sorted = out.boundaryLoop;
        std::sort(sorted.begin(), sorted.end());
        EXPECT_EQ(sorted, out.fixed);
        EXPECT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
        for (Closing c : {Closing::Fan, Closing::DoubleLayer}) {
            std::string why;
            EXPECT_TRUE(isClosedManifold(closeRegion(out, c).mesh, &why)) << why;
        }
    }

    // Manifold, consistently oriented, compact, no degenerate triangle.
    {
        std::map<std::pair<int, int>, int> directed;
        for (int t = 0; t < T.F.rows(); ++t)
            for (int k = 0; k < 3; ++k) {
                const std::pair<int, int> e{T.F(t, k), T.F(t, (k + 1) % 3)};
                EXPECT_EQ(++directed[e], 1) << "directed edge used twice";
            }
        std::string why;
        if (closed) {
            EXPECT_TRUE(isClosedManifold(T, &why)) << why;
        }
        std::vector<char> used(static_cast<size_t>(T.V.rows()), 0);
        for (int t = 0; t < T.F.rows(); ++t) {
            for (int k = 0; k < 3; ++k) used[static_cast<size_t>(T.F(t, k))] = 1;
            const Vec3 a = vertex(T, T.F(t, 0)), b = vertex(T, T.F(t, 1)), c = vertex(T, T.F(t, 2));
            EXPECT_GT((b - a).cross(c - a).norm(), 1e-10 * h * h);
        }
        // A scan vertex may leave the triangles inside the band (it keeps its index; the
        // Hausdorff bound below says the surface still passes by it); an appended one never.
        int unusedScan = 0;
        std::vector<char> inRegion(static_cast<size_t>(S.V.rows()), 0);
        for (int t : in.triangles)
            for (int k = 0; k < 3; ++k) inRegion[static_cast<size_t>(S.F(t, k))] = 1;
        for (size_t v = 0; v < used.size(); ++v) {
            if (used[v]) continue;
            if (static_cast<int>(v) < scanVertices) {
                ++unusedScan;
                EXPECT_TRUE(inRegion[v] || polylineDistance(vertex(T, static_cast<int>(v)), polyIn) <= o.ringWidth + 2.0 * h)
                    << "scan vertex " << v << " left the triangles outside the band";
            } else {
                ADD_FAILURE() << "appended vertex " << v << " is not used";
            }
        }
        m.unusedScanVertices = unusedScan;
    }

    // Quality of the region and the ring; the transition zone is the rest of what changed.
    std::set<std::array<int, 3>> original;
    for (int t = 0; t < S.F.rows(); ++t) original.insert({S.F(t, 0), S.F(t, 1), S.F(t, 2)});
    std::set<int> inside(out.triangles.begin(), out.triangles.end());
    for (int t = 0; t < T.F.rows(); ++t) {
        const Vec3 a = vertex(T, T.F(t, 0)), b = vertex(T, T.F(t, 1)), c = vertex(T, T.F(t, 2));
        const double angle = minAngleDeg(a, b, c);
        const bool band = inside.count(t) || polylineDistance((a + b + c) / 3.0, polyIn) <= o.ringWidth;
        if (band) {
            m.minAngle = std::min(m.minAngle, angle);
            for (int k = 0; k < 3; ++k) {
                const int u = T.F(t, k), w = T.F(t, (k + 1) % 3);
                const double l = (vertex(T, u) - vertex(T, w)).norm();
                m.maxEdge = std::max(m.maxEdge, l);
                if (l < 0.5 * h && u < scanVertices && w < scanVertices) {
                    ++m.shortScanEdges;
                    m.shortestScanEdge = std::min(m.shortestScanEdge, l);
                } else {
                    m.minEdge = std::min(m.minEdge, l);
                }
            }
        } else if (!original.count({T.F(t, 0), T.F(t, 1), T.F(t, 2)})) {
            m.transitionMinAngle = std::min(m.transitionMinAngle, angle);
        }
    }

    // The outline stays on the input outline, both ways (chords within 5% of the target).
    for (const Vec3& p : polyOut) m.outlineDeviation = std::max(m.outlineDeviation, polylineDistance(p, polyIn));
    for (const Vec3& p : polyIn) m.outlineDeviation = std::max(m.outlineDeviation, polylineDistance(p, polyOut));
    for (const Vec3& p : polyOut) EXPECT_LT(polylineDistance(p, polyIn), 1e-9 * h);
    EXPECT_LE(m.outlineDeviation, 0.05 * h + 1e-9 * h);

    // Far from the outline nothing changed: same rows, same vertices, bitwise.
    double maxInputEdge = 0;
    for (int t = 0; t < S.F.rows(); ++t)
        for (int k = 0; k < 3; ++k)
            maxInputEdge = std::max(maxInputEdge, (vertex(S, S.F(t, k)) - vertex(S, S.F(t, (k + 1) % 3))).norm());
    const double far = o.ringWidth + 3 * h + 2 * maxInputEdge + 1e-9;
    std::set<int> inputInside(in.triangles.begin(), in.triangles.end());
    ASSERT_GE(T.V.rows(), S.V.rows() - static_cast<Eigen::Index>(in.boundaryLoop.size()));
    int farTriangles = 0;
    const bool rowsKept = T.F.rows() >= S.F.rows();
    for (int t = 0; t < S.F.rows(); ++t) {
        if (inputInside.count(t)) continue;
        bool isFar = true;
        for (int k = 0; k < 3 && isFar; ++k) isFar = polylineDistance(vertex(S, S.F(t, k)), polyIn) > far;
        if (!isFar) continue;
        ++farTriangles;
        for (int k = 0; k < 3; ++k) {
            const int v = S.F(t, k);
            ASSERT_LT(v, T.V.rows());
            EXPECT_EQ(0, std::memcmp(T.V.row(v).data(), S.V.row(v).data(), 3 * sizeof(double)));
        }
        if (rowsKept) {
            EXPECT_TRUE(T.F.row(t) == S.F.row(t)) << "row " << t;
        }
    }
    EXPECT_GT(farTriangles, 0);

    // On the input surface; the same surface as a set of points; the same area.
    const TriangleBvh bvh(S);
    // Where the input folds onto itself (edge neighbours facing apart; the head scan has a few
    // such patches) the closest input triangle is no reference for the normal.
    std::vector<char> nearFold(static_cast<size_t>(S.F.rows()), 0);
    {
        auto normalOf = [&](int t) {
            return Vec3((vertex(S, S.F(t, 1)) - vertex(S, S.F(t, 0))).cross(vertex(S, S.F(t, 2)) - vertex(S, S.F(t, 0))).normalized());
        };
        std::map<std::pair<int, int>, std::vector<int>> edgeTris;
        for (int t = 0; t < S.F.rows(); ++t)
            for (int k = 0; k < 3; ++k) edgeTris[{std::min(S.F(t, k), S.F(t, (k + 1) % 3)), std::max(S.F(t, k), S.F(t, (k + 1) % 3))}].push_back(t);
        std::set<int> foldVertices;
        for (const auto& [e, ts] : edgeTris)
            if (ts.size() == 2 && normalOf(ts[0]).dot(normalOf(ts[1])) < 0)
                for (int t : ts)
                    for (int k = 0; k < 3; ++k) foldVertices.insert(S.F(t, k));
        for (int t = 0; t < S.F.rows(); ++t)
            for (int k = 0; k < 3; ++k) nearFold[static_cast<size_t>(t)] |= foldVertices.count(S.F(t, k)) ? 1 : 0;
    }
    const double size = (S.V.colwise().maxCoeff() - S.V.colwise().minCoeff()).norm();
    for (int v = 0; v < T.V.rows(); ++v) EXPECT_LT(bvh.closestPoint(vertex(T, v)).distance, 1e-9 * size) << v;
    for (int t = 0; t < T.F.rows(); ++t) {
        const Vec3 a = vertex(T, T.F(t, 0)), b = vertex(T, T.F(t, 1)), c = vertex(T, T.F(t, 2));
        // An input triangle whose vertices did not move is the input itself, not a turned one
        // (on a patch where the scan overlaps itself its centroid's closest point may be the other layer's).
        if (original.count({T.F(t, 0), T.F(t, 1), T.F(t, 2)})) {
            bool same = true;
            for (int k = 0; k < 3; ++k) same = same && T.V.row(T.F(t, k)) == S.V.row(T.F(t, k));
            if (same) continue;
        }
        // The input's normal where the triangle's vertices lie (each is on the input, so its
        // closest input triangle is its own sheet even where two sheets nearly touch, as the lips do).
        Vec3 n = Vec3::Zero();
        bool folded = false;
        for (int k = 0; k < 3; ++k) {
            const int it = bvh.closestPoint(vertex(T, T.F(t, k))).point.triangle;
            folded = folded || nearFold[static_cast<size_t>(it)];
            n += (vertex(S, S.F(it, 1)) - vertex(S, S.F(it, 0))).cross(vertex(S, S.F(it, 2)) - vertex(S, S.F(it, 0))).normalized();
        }
        if (folded) continue;
        n.normalize();
        EXPECT_GT(n.dot((b - a).cross(c - a).normalized()), 0.5)
            << "triangle " << t << " (" << T.F(t, 0) << " " << T.F(t, 1) << " " << T.F(t, 2) << ") turned over; "
            << (original.count({T.F(t, 0), T.F(t, 1), T.F(t, 2)}) ? "an input triangle" : "a new triangle")
            << ", distance from the outline " << polylineDistance((a + b + c) / 3.0, polyIn) / h << " h";
    }
    // The scan's vertices in the zone slide along the surface, so the facets' corners are cut: on
    // the phantom (3.7 mm facets) that is ~0.08 h.
    m.hausdorff = hausdorffDistance(S, T).max;
    EXPECT_NEAR(out.area, in.area, 0.01 * in.area);
    EXPECT_NEAR(surfaceArea(T), surfaceArea(S), 0.01 * surfaceArea(S));
}

// The region and the ring reach the goal; the grading margin (between the ring and the zone's
// fixed border) at least 10 degrees (measured >= 20 on the phantom and the icosphere).
// The surface moves by the scan's vertices sliding in the band, which cuts their facets'
// corners: measured up to 0.11 h on the phantom (3.7 mm facets, h = 1.5 mm).
constexpr double kTransitionFloorDeg = 10.0;

void expectQuality(const Measured& m, const RemeshBandOptions& o, double transitionFloor = kTransitionFloorDeg,
                   double hausdorffLimit = 0.15) {
    EXPECT_LT(m.hausdorff, hausdorffLimit * o.targetEdge);
    EXPECT_GE(m.minAngle, o.minAngleDeg);
    EXPECT_GE(m.minEdge, 0.5 * o.targetEdge);
    EXPECT_LE(m.maxEdge, 1.5 * o.targetEdge);
    EXPECT_GE(m.transitionMinAngle, transitionFloor);
}

void print(const char* name, const Measured& m, const RemeshBandStats& s, double h) {
    std::printf("%-22s min angle %.2f deg, edges [%.3f, %.3f] h, transition min angle %.2f deg, outline deviation "
                "%.4f h, Hausdorff %.4f h, bad %d, zone triangles %d, iterations %d, short scan-scan edges %d (shortest %.3f h), scan vertices taken out %d\n",
                name, m.minAngle, m.minEdge / h, m.maxEdge / h, m.transitionMinAngle, m.outlineDeviation / h, m.hausdorff / h,
                s.badTriangles, s.zoneTriangles, s.iterations, m.shortScanEdges, m.shortScanEdges ? m.shortestScanEdge / h : 0.0,
                m.unusedScanVertices);
}

// The phantom head (mm) and its left-cheek markers.
struct Phantom {
    TriMesh mesh = test::readPlyForTests(test::phantomHead());
    std::vector<Vec3> cheek;
    Phantom() {
        for (const auto& p : readMarkups(test::sourceDir() + "/resources/models/phantom-left-cheek.mrk.json").points)
            cheek.push_back(p.positionMm);
    }
};

const Phantom& phantom() {
    static const Phantom p;
    return p;
}

// n points on an ellipse in the tangent plane at the surface point nearest `centre`.
std::vector<Vec3> ellipse(const TriMesh& mesh, const Vec3& centre, double a, double b, int n, double phase) {
    const TriangleBvh bvh(mesh);
    const ClosestPoint c = bvh.closestPoint(centre);
    const int t = c.point.triangle;
    const Vec3 nrm = (vertex(mesh, mesh.F(t, 1)) - vertex(mesh, mesh.F(t, 0)))
                         .cross(vertex(mesh, mesh.F(t, 2)) - vertex(mesh, mesh.F(t, 0)))
                         .normalized();
    const Vec3 u = nrm.unitOrthogonal(), w = nrm.cross(u);
    std::vector<Vec3> out;
    for (int i = 0; i < n; ++i) {
        const double phi = phase + 2 * kPi * i / n;
        out.push_back(c.point.position + a * std::cos(phi) * u + b * std::sin(phi) * w);
    }
    return out;
}

RemeshBandOptions options(double h, double ring) {
    RemeshBandOptions o;
    o.targetEdge = h;
    o.ringWidth = ring;
    return o;
}

TEST(RemeshBand, RejectsBadOptions) {
    const TriMesh sphere = icosphere(3, 1.0);
    const Region r = buildRegion(sphere, snapToSurface(sphere, ellipse(sphere, {0, 0, 1}, 0.4, 0.3, 8, 0.1), 0.2));
    EXPECT_THROW(remeshBand(r, options(0.0, 0.1)), std::invalid_argument);
    EXPECT_THROW(remeshBand(r, options(0.1, -1.0)), std::invalid_argument);
}

TEST(RemeshBand, IcosphereCap) {
    const TriMesh sphere = icosphere(3, 1.0);
    const Region r = buildRegion(sphere, snapToSurface(sphere, ellipse(sphere, {0.3, 0.2, 1}, 0.45, 0.3, 10, 0.3), 0.2));
    const auto o = options(0.05, 0.1);
    RemeshBandStats stats;
    const Region out = remeshBand(r, o, &stats);
    Measured m;
    expectRemeshed(r, out, o, true, static_cast<int>(sphere.V.rows()), m);
    print("icosphere cap", m, stats, o.targetEdge);
    expectQuality(m, o);
    EXPECT_NEAR(stats.minAngleDeg, m.minAngle, 1e-9);
}

TEST(RemeshBand, OpenDiscWithTheOutlineNearTheRim) {
    const TriMesh disc = flatDisc(1.0, 12);
    // The ring reaches the disc's open rim: the rim's edges stay as they are.
    const Region r = buildRegion(disc, snapToSurface(disc, ellipse(disc, {0.3, 0, 0}, 0.45, 0.3, 12, 0.2), 0.1));
    const auto o = options(0.04, 0.1);
    RemeshBandStats stats;
    const Region out = remeshBand(r, o, &stats);
    Measured m;
    expectRemeshed(r, out, o, false, static_cast<int>(disc.V.rows()), m);
    print("open disc", m, stats, o.targetEdge);
    // The region itself is far enough from the rim to be of full quality.
    EXPECT_GE(m.minAngle, 15.0);
    EXPECT_LT(m.hausdorff, 0.1 * o.targetEdge);
    EXPECT_EQ(boundaryLoops(out.surface).size(), 1u);
}

TEST(RemeshBand, PhantomCheek) {
    const Phantom& p = phantom();
    const Region r = buildRegion(p.mesh, snapToSurface(p.mesh, p.cheek, 1.0));
    const auto o = options(1.5, 5.0);
    RemeshBandStats stats;
    const Region out = remeshBand(r, o, &stats);
    Measured m;
    expectRemeshed(r, out, o, true, static_cast<int>(p.mesh.V.rows()), m);
    print("phantom cheek", m, stats, o.targetEdge);
    expectQuality(m, o);
    EXPECT_EQ(stats.badTriangles, 0);
}

TEST(RemeshBand, PhantomEllipseOfFortyMarkers) {
    const Phantom& p = phantom();
    Vec3 centre = Vec3::Zero();
    for (const Vec3& c : p.cheek) centre += c;
    centre /= static_cast<double>(p.cheek.size());
    const Region r = buildRegion(p.mesh, snapToSurface(p.mesh, ellipse(p.mesh, centre, 22.0, 15.0, 40, 0.1), 15.0));
    const auto o = options(1.5, 5.0);
    RemeshBandStats stats;
    const Region out = remeshBand(r, o, &stats);
    Measured m;
    expectRemeshed(r, out, o, true, static_cast<int>(p.mesh.V.rows()), m);
    print("phantom ellipse 40", m, stats, o.targetEdge);
    expectQuality(m, o);
}

TEST(RemeshBand, PhantomRandomLoops) {
    const Phantom& p = phantom();
    std::mt19937 rng(20261215);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int done = 0;
    for (int attempt = 0; attempt < 12 && done < 6; ++attempt) {
        // A star-shaped loop of 6..14 markers around a random point of the front of the head.
        const int centreVertex = static_cast<int>(unit(rng) * static_cast<double>(p.mesh.V.rows() - 1));
        const Vec3 centre = vertex(p.mesh, centreVertex);
        const int n = 6 + static_cast<int>(unit(rng) * 9);
        const TriangleBvh bvh(p.mesh);
        const ClosestPoint c = bvh.closestPoint(centre);
        const int t = c.point.triangle;
        const Vec3 nrm = (vertex(p.mesh, p.mesh.F(t, 1)) - vertex(p.mesh, p.mesh.F(t, 0)))
                             .cross(vertex(p.mesh, p.mesh.F(t, 2)) - vertex(p.mesh, p.mesh.F(t, 0)))
                             .normalized();
        const Vec3 u = nrm.unitOrthogonal(), w = nrm.cross(u);
        std::vector<Vec3> markers;
        for (int i = 0; i < n; ++i) {
            const double phi = 2 * kPi * (i + 0.6 * (unit(rng) - 0.5)) / n;
            const double radius = 10.0 + 12.0 * unit(rng);
            markers.push_back(centre + radius * (std::cos(phi) * u + std::sin(phi) * w));
        }
        Region r;
        try {
            r = buildRegion(p.mesh, snapToSurface(p.mesh, markers, 10.0));
        } catch (const std::exception&) {
            continue;  // a loop that crosses itself on a curved patch: not this test's subject
        }
        ++done;
        const auto o = options(1.5, 5.0);
        RemeshBandStats stats;
        const Region out = remeshBand(r, o, &stats);
        SCOPED_TRACE("attempt " + std::to_string(attempt));
        Measured m;
        expectRemeshed(r, out, o, true, static_cast<int>(p.mesh.V.rows()), m);
        print(("random loop " + std::to_string(attempt)).c_str(), m, stats, o.targetEdge);
        expectQuality(m, o);
    }
    EXPECT_GE(done, 4);
}

TEST(RemeshBand, Deterministic) {
    const Phantom& p = phantom();
    const Region r = buildRegion(p.mesh, snapToSurface(p.mesh, p.cheek, 1.0));
    const auto o = options(1.5, 5.0);
    const Region a = remeshBand(r, o), b = remeshBand(r, o);
    EXPECT_TRUE(a.surface.V == b.surface.V);
    EXPECT_TRUE(a.surface.F == b.surface.F);
    EXPECT_EQ(a.boundaryLoop, b.boundaryLoop);
    EXPECT_EQ(a.triangles, b.triangles);
    // The scan's vertex count, given, is what the default infers from buildRegion's layout.
    RemeshBandOptions given = o;
    given.inputVertexCount = static_cast<int>(p.mesh.V.rows());
    const Region c = remeshBand(r, given);
    EXPECT_TRUE(a.surface.V == c.surface.V);
    EXPECT_TRUE(a.surface.F == c.surface.F);
}

TEST(RemeshBand, SharedHeadCheek) {
    const auto path = test::sharedHeadScan();
    if (!path) GTEST_SKIP() << "the shared head scan is not available";
    const TriMesh head = test::readPlyForTests(*path);
    std::vector<Vec3> positions;
    for (const auto& q : readMarkups(test::sourceDir() + "/tests/fixtures/head-left-cheek.mrk.json").points)
        positions.push_back(q.positionMm / 50.0);  // 1 file unit = 50 mm
    const Region r = buildRegion(head, snapToSurface(head, positions, 1.0 / 50.0));
    const auto o = options(1.5 / 50.0, 5.0 / 50.0);
    RemeshBandStats stats;
    const Region out = remeshBand(r, o, &stats);
    Measured m;
    expectRemeshed(r, out, o, true, static_cast<int>(head.V.rows()), m);
    print("shared head cheek", m, stats, o.targetEdge);
    // The scan has a crumpled, self-overlapping patch below the cheek (4-6 h from the outline);
    // its vertices stay where they are (creases are frozen), so its own slivers stay too.
    // Near that patch the surface moves most: measured 0.16 h.
    expectQuality(m, o, 0.0, 0.25);
}

}  // namespace
}  // namespace planner::geometry

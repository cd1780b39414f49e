// The smooth outline: the spline, the region cut along it, and the plausibility refusals
// (holes inside, outlines that do not close around a patch).
#include <gtest/gtest.h>

#include <cmath>

#include "numbers.h"
#include "planner/geometry/outline_curve.h"
#include "planner/geometry/primitives.h"
#include "planner/geometry/region.h"
#include "planner/geometry/snap_to_surface.h"
#include "region_checks.h"

namespace planner::geometry {
namespace {

using testing::expectRegionInvariants;
using planner::test::kPi;

std::vector<Vec3> circle(int n, double r, double phase = 0.21) {
    std::vector<Vec3> out;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * kPi * (i + phase) / n;
        out.push_back(Vec3(r * std::cos(a), r * std::sin(a), 0));
    }
    return out;
}

TEST(OutlineCurve, InterpolatesTheControlsAndStaysNearACircle) {
    const auto controls = circle(8, 1.0);
    std::vector<int> segmentOf;
    const auto curve = closedCatmullRom(controls, 0.02, &segmentOf);
    ASSERT_EQ(curve.size(), segmentOf.size());
    // Every control point is a sample, at the start of its segment.
    size_t found = 0;
    for (size_t k = 0; k < curve.size(); ++k)
        if (k == 0 || segmentOf[k] != segmentOf[k - 1]) {
            EXPECT_LT((curve[k] - controls[static_cast<size_t>(segmentOf[k])]).norm(), 1e-15);
            ++found;
        }
    EXPECT_EQ(found, controls.size());
    // Through 8 points of a unit circle the spline stays within ~1 % of the circle, whereas the
    // polygon's chords sag by 1 - cos(pi/8) = 7.6 %.
    double worst = 0;
    for (const auto& p : curve) worst = std::max(worst, std::abs(p.norm() - 1.0));
    EXPECT_LT(worst, 0.01);
    // Samples are at most about `spacing` apart.
    for (size_t k = 0; k < curve.size(); ++k) EXPECT_LT((curve[(k + 1) % curve.size()] - curve[k]).norm(), 0.03);
}

TEST(OutlineCurve, RefusesBadInput) {
    EXPECT_THROW(closedCatmullRom({Vec3::Zero(), Vec3::UnitX()}, 0.1), std::invalid_argument);
    EXPECT_THROW(closedCatmullRom(circle(4, 1.0), 0.0), std::invalid_argument);
}

TEST(SmoothRegion, BoundaryFollowsTheCircleNotThePolygon) {
    const TriMesh disc = flatDisc(1.0, 24);
    const auto markers = snapToSurface(disc, circle(10, 0.6), 0.05);
    RegionOptions smooth;
    smooth.spacing = 0.02;
    const Region region = buildRegion(disc, markers, smooth);
    expectRegionInvariants(disc, region);
    double worst = 0;
    for (int v : region.boundaryLoop) worst = std::max(worst, std::abs(region.surface.V.row(v).norm() - 0.6));
    EXPECT_LT(worst, 0.006);  // the decagon's chords sag 0.6 (1 - cos 18°) = 0.03
    EXPECT_NEAR(region.area, kPi * 0.36, 0.01 * kPi * 0.36);
    EXPECT_GT(region.curve.size(), 150u);

    RegionOptions polygon;
    polygon.shape = OutlineShape::Polygon;
    const Region decagon = buildRegion(disc, markers, polygon);
    EXPECT_NEAR(decagon.area, 5 * std::sin(2 * kPi / 10) * 0.36, 0.01);  // the polygon, as the source system cut it
}

TEST(SmoothRegion, MarkerOrderDoesNotMatter) {
    const TriMesh disc = flatDisc(1.0, 16);
    auto pts = circle(7, 0.5);
    RegionOptions o;
    o.spacing = 0.03;
    const Region ccw = buildRegion(disc, snapToSurface(disc, pts, 0.05), o);
    std::reverse(pts.begin(), pts.end());
    const Region cw = buildRegion(disc, snapToSurface(disc, pts, 0.05), o);
    // The same curve either way; only which mesh vertex a sample snaps to may differ.
    EXPECT_NEAR(ccw.area, cw.area, 5e-4 * ccw.area);
}

TEST(SmoothRegion, SelfCrossingOutlineIsRefused) {
    const TriMesh disc = flatDisc(1.0, 16);
    const auto markers = snapToSurface(disc, {{-0.5, -0.5, 0}, {0.5, 0.5, 0}, {0.5, -0.5, 0}, {-0.5, 0.5, 0}}, 0.05);
    try {
        buildRegion(disc, markers, RegionOptions{});
        FAIL();
    } catch (const RegionError& e) {
        EXPECT_NE(std::string(e.what()).find("crosses or touches itself"), std::string::npos) << e.what();
    }
}

TEST(RegionPlausibility, AHoleInsideTheOutlineIsRefusedNamingAMarker) {
    // A disc with a hole in the middle (an open scan's eye), outlined around the hole.
    const TriMesh disc = flatDisc(1.0, 16);
    TriMesh holed = disc;
    Eigen::Index kept = 0;
    for (Eigen::Index t = 0; t < disc.F.rows(); ++t) {
        const Vec3 c = (disc.V.row(disc.F(t, 0)) + disc.V.row(disc.F(t, 1)) + disc.V.row(disc.F(t, 2))) / 3.0;
        if ((c - Vec3(0.1, 0, 0)).norm() > 0.15) holed.F.row(kept++) = disc.F.row(t);
    }
    holed.F.conservativeResize(kept, 3);
    for (OutlineShape shape : {OutlineShape::Smooth, OutlineShape::Polygon}) {
        RegionOptions o;
        o.shape = shape;
        o.spacing = 0.03;
        try {
            buildRegion(holed, snapToSurface(holed, circle(6, 0.6), 0.05), o);
            FAIL();
        } catch (const RegionError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("contains a hole"), std::string::npos) << what;
            EXPECT_NE(what.find("marker "), std::string::npos) << what;
        }
    }
}

// Issue 12: on a closed head a hole or a fin inside the outline left the rest of the head as the
// only side without an open edge, and the whole head became the region. Each is refused naming
// its cause (and a marker near it), whatever the outline's shape.
namespace {

// A loop of 8 markers 0.9 rad from the pole of the unit sphere (the cap ~2.4, the rest ~10.2).
std::vector<Vec3> capLoop() {
    std::vector<Vec3> pts;
    for (int i = 0; i < 8; ++i) {
        const double a = 2 * kPi * (i + 0.3) / 8, polar = 0.9;
        pts.push_back(Vec3(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), std::cos(polar)));
    }
    return pts;
}

// The triangle of `m` whose centroid is nearest to p.
Eigen::Index triangleNear(const TriMesh& m, const Vec3& p) {
    Eigen::Index best = 0;
    double bestDistance = 1e300;
    for (Eigen::Index t = 0; t < m.F.rows(); ++t) {
        const Vec3 c = (m.V.row(m.F(t, 0)) + m.V.row(m.F(t, 1)) + m.V.row(m.F(t, 2))) / 3.0;
        if ((c - p).norm() < bestDistance) bestDistance = (c - p).norm(), best = t;
    }
    return best;
}

void expectRefused(const TriMesh& mesh, const std::string& cause) {
    for (OutlineShape shape : {OutlineShape::Smooth, OutlineShape::Polygon}) {
        RegionOptions o;
        o.shape = shape;
        o.spacing = 0.05;
        o.mmPerUnit = 100.0;
        try {
            const Region r = buildRegion(mesh, snapToSurface(mesh, capLoop(), 0.05), o);
            ADD_FAILURE() << "accepted, area " << r.area << " (" << (shape == OutlineShape::Smooth ? "smooth" : "polygon")
                          << ")";
        } catch (const RegionError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(cause), std::string::npos) << what;
            EXPECT_NE(what.find("marker "), std::string::npos) << what;
            EXPECT_NE(what.find(" mm from it"), std::string::npos) << what;
        }
    }
}

}  // namespace

TEST(RegionPlausibility, AHoleInsideTheOutlineOfAClosedSurfaceIsRefusedAsAHole) {
    const TriMesh ball = icosphere(4, 1.0);
    TriMesh holed = ball;
    Eigen::Index kept = 0;
    for (Eigen::Index t = 0; t < ball.F.rows(); ++t) {
        const Vec3 c = (ball.V.row(ball.F(t, 0)) + ball.V.row(ball.F(t, 1)) + ball.V.row(ball.F(t, 2))) / 3.0;
        if ((c - Vec3(0, 0, 1)).norm() > 0.2) holed.F.row(kept++) = ball.F.row(t);
    }
    ASSERT_LT(kept, ball.F.rows());
    holed.F.conservativeResize(kept, 3);
    expectRefused(holed, "contains a hole");
}

TEST(RegionPlausibility, AFinInsideTheOutlineOfAClosedSurfaceIsRefusedAsNonManifold) {
    // A flap standing on an edge near the pole: that edge has three triangles.
    TriMesh fin = icosphere(4, 1.0);
    const Eigen::Index t = triangleNear(fin, Vec3(0.1, 0.1, 1.0));
    const int a = fin.F(t, 0), b = fin.F(t, 1);
    const Vec3 tip = 0.5 * (fin.V.row(a) + fin.V.row(b)).transpose() + Vec3(0, 0, 0.15);
    fin.V.conservativeResize(fin.V.rows() + 1, 3);
    fin.V.row(fin.V.rows() - 1) = tip.transpose();
    fin.F.conservativeResize(fin.F.rows() + 1, 3);
    fin.F.row(fin.F.rows() - 1) << a, b, static_cast<int>(fin.V.rows() - 1);
    expectRefused(fin, "non-manifold edge");
}

TEST(RegionPlausibility, ATriangleStoredTwiceInsideTheOutlineIsRefusedAsNonManifold) {
    // A scan's doubled triangle (the copy facing the other way): no open edge, three triangles on
    // each of its edges. Without the check it passed into the region unnoticed.
    TriMesh doubled = icosphere(4, 1.0);
    const Eigen::Index t = triangleNear(doubled, Vec3(0, 0, 1.0));
    doubled.F.conservativeResize(doubled.F.rows() + 1, 3);
    doubled.F.row(doubled.F.rows() - 1) << doubled.F(t, 0), doubled.F(t, 2), doubled.F(t, 1);
    expectRefused(doubled, "non-manifold edge");
}

TEST(RegionPlausibility, ATriangleWithARepeatedCornerInsideTheOutlineIsRefusedAsDegenerate) {
    TriMesh degenerate = icosphere(4, 1.0);
    const Eigen::Index t = triangleNear(degenerate, Vec3(0, 0, 1.0));
    degenerate.F.conservativeResize(degenerate.F.rows() + 1, 3);
    degenerate.F.row(degenerate.F.rows() - 1) << degenerate.F(t, 0), degenerate.F(t, 0), degenerate.F(t, 1);
    expectRefused(degenerate, "degenerate triangle");
}

// A sliver of no area with three corners (a T-junction closed by a flat triangle) inside the
// outline is kept: it breaks neither the region nor the result (triangle_defects.h).
TEST(RegionPlausibility, ATriangleOfNoAreaInsideTheOutlineIsKept) {
    TriMesh sliver = icosphere(4, 1.0);
    const Eigen::Index t = triangleNear(sliver, Vec3(0, 0, 1.0));
    const int a = sliver.F(t, 0), b = sliver.F(t, 1), c = sliver.F(t, 2);
    const int m = static_cast<int>(sliver.V.rows());
    sliver.V.conservativeResize(m + 1, 3);
    sliver.V.row(m) = 0.5 * (sliver.V.row(a) + sliver.V.row(b));
    sliver.F.row(t) << a, m, c;
    sliver.F.conservativeResize(sliver.F.rows() + 2, 3);
    sliver.F.row(sliver.F.rows() - 2) << m, b, c;
    sliver.F.row(sliver.F.rows() - 1) << m, a, b;  // the flat one, closing a-b against its neighbour
    const TriMesh ball = icosphere(4, 1.0);
    RegionOptions o;
    o.spacing = 0.05;
    const Region with = buildRegion(sliver, snapToSurface(sliver, capLoop(), 0.05), o);
    const Region without = buildRegion(ball, snapToSurface(ball, capLoop(), 0.05), o);
    EXPECT_NEAR(with.area, without.area, 1e-9 * without.area);
}

TEST(RegionPlausibility, AnOutlineThatEnclosesFarMoreThanItSpansIsRefused) {
    // On a sphere, a small loop near the pole whose "inside" is forced to be the large side: a
    // cap cut away by removing its triangles' neighbourhood is not needed; instead ask for a
    // ratio below what the true cap has, and check the refusal and its numbers.
    const TriMesh ball = icosphere(4, 1.0);
    std::vector<Vec3> pts;
    for (int i = 0; i < 8; ++i) {
        const double a = 2 * kPi * (i + 0.3) / 8, polar = 0.9;
        pts.push_back(Vec3(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), std::cos(polar)));
    }
    RegionOptions o;
    o.spacing = 0.05;
    o.mmPerUnit = 10.0;
    const Region cap = buildRegion(ball, snapToSurface(ball, pts, 0.05), o);
    EXPECT_GT(cap.area, cap.spanningArea);        // a cap bulges over its disc...
    EXPECT_LT(cap.area, 1.5 * cap.spanningArea);  // ...by far less than any threshold
    o.maxAreaRatio = 0.5 * cap.area / cap.spanningArea;
    try {
        buildRegion(ball, snapToSurface(ball, pts, 0.05), o);
        FAIL();
    } catch (const RegionError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("does not close around a patch"), std::string::npos) << what;
        EXPECT_NE(what.find("cm²"), std::string::npos) << what;
    }
}

}  // namespace
}  // namespace planner::geometry

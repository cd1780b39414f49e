// The smooth outline: the spline, the region cut along it, and the plausibility refusals
// (holes inside, outlines that do not close around a patch).
#include <gtest/gtest.h>

#include <cmath>

#include "planner/geometry/outline_curve.h"
#include "planner/geometry/primitives.h"
#include "planner/geometry/region.h"
#include "planner/geometry/snap_to_surface.h"
#include "region_checks.h"

namespace planner::geometry {
namespace {

using testing::expectRegionInvariants;
const double kPi = std::acos(-1.0);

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

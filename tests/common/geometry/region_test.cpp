#include <gtest/gtest.h>

#include <cmath>

#include "numbers.h"
#include "planner/geometry/closing.h"
#include "planner/geometry/primitives.h"
#include "planner/geometry/refine_region.h"
#include "planner/geometry/region.h"
#include "planner/geometry/snap_to_surface.h"
#include "planner/geometry/subdivide_midpoint.h"
#include "region_checks.h"

namespace planner::geometry {
namespace {

using testing::expectRegionInvariants;

using planner::test::kPi;

std::vector<SurfacePoint> markersAt(const TriMesh& mesh, const std::vector<Vec3>& positions) {
    return snapToSurface(mesh, positions, 0.05);
}

std::vector<Vec3> square(double half) {
    return {{-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0}};
}

// n markers on the circle of polar angle `polar` on the unit sphere.
std::vector<Vec3> latitude(int n, double polar, double radius) {
    std::vector<Vec3> out;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * kPi * (i + 0.37) / n;
        const Vec3 dir(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), std::cos(polar));
        out.push_back(radius * dir);
    }
    return out;
}

TriMesh torus(double big, double small, int nu, int nv) {
    TriMesh m;
    m.V.resize(nu * nv, 3);
    m.F.resize(2 * nu * nv, 3);
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const double u = 2 * kPi * i / nu, v = 2 * kPi * j / nv;
            m.V.row(i * nv + j) << (big + small * std::cos(v)) * std::cos(u), (big + small * std::cos(v)) * std::sin(u),
                small * std::sin(v);
            const int a = i * nv + j, b = ((i + 1) % nu) * nv + j, c = ((i + 1) % nu) * nv + (j + 1) % nv,
                      d = i * nv + (j + 1) % nv;
            m.F.row(2 * (i * nv + j)) << a, b, c;
            m.F.row(2 * (i * nv + j) + 1) << a, c, d;
        }
    return m;
}

TEST(Region, SquareOnADiscIsCutStraight) {
    const TriMesh disc = flatDisc(1.0, 10);
    const Region region = buildRegion(disc, markersAt(disc, square(0.5)));
    expectRegionInvariants(disc, region);
    // The sides are plane cuts: every boundary vertex is on the square's outline, up to the
    // on-plane snap (5% of the mean edge, ~0.1 here).
    for (int v : region.boundaryLoop) {
        const Vec3 p = region.surface.V.row(v);
        const double off = std::min(std::abs(std::abs(p.x()) - 0.5), std::abs(std::abs(p.y()) - 0.5));
        EXPECT_LT(off, 0.01) << p.transpose();
        EXPECT_LT(p.cwiseAbs().maxCoeff(), 0.5 + 0.01);
    }
    EXPECT_NEAR(region.area, 1.0, 0.02);
    EXPECT_EQ(region.edgePathSegments, 0);
    // Its fan closing is flat: no volume.
    EXPECT_NEAR(signedVolume(closeRegion(region, Closing::Fan).mesh), 0.0, 1e-12);
}

TEST(Region, OrderOfMarkersDoesNotChooseTheSide) {
    const TriMesh disc = flatDisc(1.0, 10);
    auto pts = square(0.4);
    const Region ccw = buildRegion(disc, markersAt(disc, pts));
    std::reverse(pts.begin(), pts.end());
    const Region cw = buildRegion(disc, markersAt(disc, pts));
    expectRegionInvariants(disc, cw);
    EXPECT_NEAR(ccw.area, cw.area, 1e-12);
    EXPECT_NEAR(ccw.area, 0.64, 0.02);
}

TEST(Region, TriangleOfMarkersOffCentre) {
    const TriMesh disc = flatDisc(2.0, 12);
    const std::vector<Vec3> pts{{0.3, 0.2, 0}, {1.4, 0.5, 0}, {0.6, 1.3, 0}};
    const Region region = buildRegion(disc, markersAt(disc, pts));
    expectRegionInvariants(disc, region);
    const double exact = 0.5 * std::abs((pts[1] - pts[0]).cross(pts[2] - pts[0]).z());
    EXPECT_NEAR(region.area, exact, 0.03 * exact);
}

TEST(Region, SphericalCapAndItsClosings) {
    const double r = 1.0, polar = 0.7;
    const TriMesh ball = icosphere(5, r);
    const Region region = buildRegion(ball, markersAt(ball, latitude(48, polar, r)));
    expectRegionInvariants(ball, region);
    const double h = r * (1 - std::cos(polar));
    EXPECT_NEAR(region.area, 2 * kPi * r * h, 0.01 * 2 * kPi * r * h);
    EXPECT_EQ(region.edgePathSegments, 0);
    const ClosedRegion fan = closeRegion(region, Closing::Fan);
    const double cap = kPi * h * h * (3 * r - h) / 3;
    EXPECT_NEAR(signedVolume(fan.mesh), cap, 0.03 * cap);
    EXPECT_EQ(fan.toSurface.back(), -1);
    const ClosedRegion layer = closeRegion(region, Closing::DoubleLayer);
    EXPECT_NEAR(signedVolume(layer.mesh), 0.0, 1e-14);
    EXPECT_GE(static_cast<size_t>(std::count(layer.toSurface.begin(), layer.toSurface.end(), -1)), layer.movable.size());
    // The cut keeps the sphere closed and its volume.
    EXPECT_TRUE(isClosedManifold(region.surface));
    EXPECT_NEAR(signedVolume(region.surface), signedVolume(ball), 1e-12);
}

TEST(Region, InsideIsTheSmallerSideOfAClosedSurface) {
    const TriMesh ball = icosphere(4, 1.0);
    // Markers below the equator: the small side is the cap around the south pole.
    const double polar = 2.2;
    const Region region = buildRegion(ball, markersAt(ball, latitude(16, polar, 1.0)));
    expectRegionInvariants(ball, region);
    for (int v : region.vertices) EXPECT_LT(region.surface.V(v, 2), std::cos(polar) + 0.05);
    EXPECT_NEAR(region.area, 2 * kPi * (1 + std::cos(polar)), 0.03 * 2 * kPi * (1 + std::cos(polar)));
}

TEST(Region, OpenSurfaceInsideAvoidsTheOpenBoundary) {
    // The square covers more than half the disc, yet the inside is the square.
    const TriMesh disc = flatDisc(1.0, 10);
    const Region region = buildRegion(disc, markersAt(disc, square(0.65)));
    expectRegionInvariants(disc, region);
    EXPECT_GT(region.area, 0.5 * surfaceArea(disc));
    EXPECT_NEAR(region.area, 1.3 * 1.3, 0.03);
}

TEST(Region, SideAcrossAHoleFallsBackToTheEdgePath) {
    // An annulus: the straight side from the first marker to the second would cross the hole,
    // so that one side follows mesh edges around it.
    const TriMesh disc = flatDisc(1.0, 12);
    TriMesh annulus = disc;
    Eigen::Index kept = 0;
    for (Eigen::Index t = 0; t < disc.F.rows(); ++t) {
        const Vec3 c = (disc.V.row(disc.F(t, 0)) + disc.V.row(disc.F(t, 1)) + disc.V.row(disc.F(t, 2))) / 3.0;
        if (c.norm() > 0.3) annulus.F.row(kept++) = disc.F.row(t);
    }
    annulus.F.conservativeResize(kept, 3);
    const Region region = buildRegion(annulus, markersAt(annulus, {{-0.6, -0.1, 0}, {0.6, -0.1, 0}, {0, -0.85, 0}}));
    expectRegionInvariants(annulus, region);
    EXPECT_EQ(region.edgePathSegments, 1);
    for (int v : region.vertices) EXPECT_LT(region.surface.V(v, 1), 0.0);
}

TEST(RegionErrors, FewerThanThreeMarkers) {
    const TriMesh disc = flatDisc(1.0, 4);
    try {
        buildRegion(disc, markersAt(disc, {{0, 0, 0}, {0.5, 0, 0}}));
        FAIL();
    } catch (const RegionError& e) {
        EXPECT_NE(std::string(e.what()).find("at least 3 markers"), std::string::npos) << e.what();
    }
}

TEST(RegionErrors, TwoConsecutiveIdenticalMarkers) {
    const TriMesh disc = flatDisc(1.0, 4);
    try {
        buildRegion(disc, markersAt(disc, {{0, 0, 0}, {0.5, 0.1, 0}, {0.5, 0.1, 0}, {0.1, 0.5, 0}}));
        FAIL();
    } catch (const RegionError& e) {
        EXPECT_NE(std::string(e.what()).find("marker 2 and marker 3 are at the same place"), std::string::npos)
            << e.what();
    }
}

TEST(RegionErrors, SelfCrossingLoop) {
    const TriMesh disc = flatDisc(1.0, 10);
    try {
        buildRegion(disc, markersAt(disc, {{-0.5, -0.5, 0}, {0.5, 0.5, 0}, {0.5, -0.5, 0}, {-0.5, 0.5, 0}}));
        FAIL();
    } catch (const RegionError& e) {
        EXPECT_NE(std::string(e.what()).find("crosses or touches itself"), std::string::npos) << e.what();
    }
    // Off the mesh's vertices too (the paths cross inside a triangle edge).
    try {
        buildRegion(disc, markersAt(disc, {{-0.43, -0.51, 0}, {0.52, 0.47, 0}, {0.49, -0.53, 0}, {-0.55, 0.44, 0}}));
        FAIL();
    } catch (const RegionError& e) {
        EXPECT_NE(std::string(e.what()).find("crosses or touches itself"), std::string::npos) << e.what();
    }
}

TEST(RegionErrors, LoopThatDoesNotSeparate) {
    const TriMesh ring = torus(2.0, 0.7, 48, 24);
    std::vector<Vec3> around;  // once around the tube
    for (int j = 0; j < 4; ++j) {
        const double v = 2 * kPi * (j + 0.3) / 4;
        around.push_back(Vec3(2.0 + 0.7 * std::cos(v), 0.013, 0.7 * std::sin(v)));
    }
    try {
        buildRegion(ring, snapToSurface(ring, around, 0.1));
        FAIL();
    } catch (const RegionError& e) {
        EXPECT_NE(std::string(e.what()).find("does not divide the surface"), std::string::npos) << e.what();
    }
}

TEST(RegionErrors, MarkersOnDifferentComponents) {
    TriMesh two = icosphere(2, 1.0);
    const Eigen::Index n = two.V.rows(), f = two.F.rows();
    two.V.conservativeResize(2 * n, 3);
    two.V.bottomRows(n) = two.V.topRows(n).rowwise() + Eigen::RowVector3d(5, 0, 0);
    two.F.conservativeResize(2 * f, 3);
    two.F.bottomRows(f) = two.F.topRows(f).array() + static_cast<int>(n);
    const std::vector<Vec3> pts{{0, 0, 1}, {0.5, 0, 0.85}, {5, 0, 1}};
    try {
        buildRegion(two, snapToSurface(two, pts, 0.1));
        FAIL();
    } catch (const RegionError& e) {
        EXPECT_NE(std::string(e.what()).find("different parts of the model"), std::string::npos) << e.what();
    }
}

TEST(SnapToSurface, FarMarkerIsNamed) {
    const TriMesh ball = icosphere(2, 1.0);
    try {
        snapToSurface(ball, {{0, 0, 1}, {0, 0, 3}}, 0.1, {"A", "Nose"});
        FAIL();
    } catch (const MarkerError& e) {
        EXPECT_NE(std::string(e.what()).find("\"Nose\""), std::string::npos) << e.what();
    }
    try {
        snapToSurface(ball, {{0, 0, std::nan("")}}, 0.1);
        FAIL();
    } catch (const MarkerError& e) {
        EXPECT_NE(std::string(e.what()).find("marker 1"), std::string::npos) << e.what();
    }
    const auto snapped = snapToSurface(ball, {{0, 0, 1.05}}, 0.1);
    EXPECT_NEAR(snapped[0].position.norm(), 1.0, 1e-9);
}

TEST(RefineRegion, ReachesTheTargetConformingly) {
    const TriMesh ball = icosphere(3, 1.0);
    const Region region = buildRegion(ball, markersAt(ball, latitude(12, 0.8, 1.0)));
    double longest = 0;
    for (int t : region.triangles)
        for (int k = 0; k < 3; ++k)
            longest = std::max(longest, (region.surface.V.row(region.surface.F(t, k)) -
                                         region.surface.V.row(region.surface.F(t, (k + 1) % 3)))
                                            .norm());
    const double target = longest / 3.5;
    const Region refined = refineRegion(region, target, 0.2);
    expectRegionInvariants(region.surface, refined);
    EXPECT_GT(refined.triangles.size(), 8 * region.triangles.size());
    for (int t : refined.triangles)
        for (int k = 0; k < 3; ++k)
            EXPECT_LE((refined.surface.V.row(refined.surface.F(t, k)) -
                       refined.surface.V.row(refined.surface.F(t, (k + 1) % 3)))
                          .norm(),
                      target);
    EXPECT_NEAR(refined.area, region.area, 1e-12);
    EXPECT_TRUE(isClosedManifold(refined.surface));  // no hanging vertex anywhere
    EXPECT_NEAR(signedVolume(refined.surface), signedVolume(region.surface), 1e-12);
    // The old boundary vertices are still on the boundary, in order.
    size_t at = 0;
    for (int v : refined.boundaryLoop)
        if (at < region.boundaryLoop.size() && v == region.boundaryLoop[at]) ++at;
    const auto start = std::find(refined.boundaryLoop.begin(), refined.boundaryLoop.end(), region.boundaryLoop[0]);
    EXPECT_EQ(start, refined.boundaryLoop.begin());
    EXPECT_EQ(at, region.boundaryLoop.size());
    // Far outside the ring nothing changed: same rows, same triangles.
    for (Eigen::Index t = 0; t < region.surface.F.rows(); ++t) {
        double nearest = 1e300;
        for (int k = 0; k < 3; ++k)
            for (int v : region.vertices)
                nearest = std::min(nearest, (region.surface.V.row(region.surface.F(t, k)) - region.surface.V.row(v)).norm());
        if (nearest > 0.2 + longest) {
            EXPECT_EQ(refined.surface.F.row(t), region.surface.F.row(t)) << "triangle " << t;
        }
    }
    EXPECT_THROW(refineRegion(region, 0.0, 0.1), std::invalid_argument);
}

TEST(RefineRegion, FlatDiscWithoutRing) {
    const TriMesh disc = flatDisc(1.0, 6);
    const Region region = buildRegion(disc, markersAt(disc, square(0.45)));
    const Region refined = refineRegion(region, 0.05, 0.0);
    expectRegionInvariants(region.surface, refined);
    EXPECT_NEAR(refined.area, region.area, 1e-12);
    EXPECT_NEAR(surfaceArea(refined.surface), surfaceArea(disc), 1e-12);
    EXPECT_EQ(boundaryLoops(refined.surface).size(), 1u);
}

}  // namespace
}  // namespace planner::geometry

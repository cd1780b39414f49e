// The feathering band: the patch a simulation moves is the region plus a band outside it.
#include <gtest/gtest.h>

#include <cmath>

#include "numbers.h"
#include "planner/geometry/boundary_loops.h"
#include "planner/geometry/grow_region.h"
#include "planner/geometry/primitives.h"
#include "planner/geometry/region.h"
#include "planner/geometry/snap_to_surface.h"
#include "region_checks.h"

namespace planner::geometry {
namespace {

using planner::test::kPi;

std::vector<SurfacePoint> circleMarkers(const TriMesh& m, double r, Vec3 centre = Vec3::Zero()) {
    std::vector<Vec3> pts;
    for (int i = 0; i < 8; ++i) {
        const double a = 2 * kPi * (i + 0.2) / 8;
        pts.push_back(centre + Vec3(r * std::cos(a), r * std::sin(a), 0));
    }
    return snapToSurface(m, pts, 0.05);
}

TEST(GrowRegion, BandOfTheAskedWidthAroundTheRegion) {
    const TriMesh disc = flatDisc(1.0, 32);
    RegionOptions o;
    o.spacing = 0.02;
    const Region region = buildRegion(disc, circleMarkers(disc, 0.4), o);
    const GrownRegion grown = growRegion(region, 0.15);
    EXPECT_DOUBLE_EQ(grown.width, 0.15);
    const Region& patch = grown.patch;
    testing::expectRegionInvariants(disc, patch);
    // Contains the region, and reaches out to about the asked width (edge graph distance is
    // longer than Euclidean, so the band is a little narrower, never wider).
    for (int t : region.triangles) EXPECT_TRUE(std::binary_search(patch.triangles.begin(), patch.triangles.end(), t));
    double rimMin = 1e9, rimMax = 0;
    for (int v : patch.boundaryLoop) {
        const double r = patch.surface.V.row(v).norm();
        rimMin = std::min(rimMin, r);
        rimMax = std::max(rimMax, r);
    }
    EXPECT_LE(rimMax, 0.4 + 0.15 + 1e-9);
    EXPECT_GT(rimMin, 0.4 + 0.15 - 0.1);
    EXPECT_EQ(patch.fixed.size(), patch.boundaryLoop.size());
    EXPECT_DOUBLE_EQ(patch.spanningArea, region.spanningArea);
}

TEST(GrowRegion, ShrinksWhereTheBandWouldReachAHole) {
    // A hole just outside the outline: a band of 0.5 would enclose it (the patch would have a
    // hole), so the band narrows until the patch is a disc again (its rim may then run along
    // part of the hole's edge: that edge is fixed, as the scan's border is).
    const TriMesh disc = flatDisc(1.0, 32);
    TriMesh holed = disc;
    Eigen::Index kept = 0;
    const Vec3 hole(0.5, 0, 0);
    for (Eigen::Index t = 0; t < disc.F.rows(); ++t) {
        const Vec3 c = (disc.V.row(disc.F(t, 0)) + disc.V.row(disc.F(t, 1)) + disc.V.row(disc.F(t, 2))) / 3.0;
        if ((c - hole).norm() > 0.06) holed.F.row(kept++) = disc.F.row(t);
    }
    holed.F.conservativeResize(kept, 3);
    RegionOptions o;
    o.spacing = 0.02;
    const Region region = buildRegion(holed, circleMarkers(holed, 0.3), o);
    const GrownRegion grown = growRegion(region, 0.5);
    EXPECT_LT(grown.width, 0.5);
    TriMesh sub = grown.patch.surface;
    sub.F.resize(static_cast<Eigen::Index>(grown.patch.triangles.size()), 3);
    for (size_t i = 0; i < grown.patch.triangles.size(); ++i)
        sub.F.row(static_cast<Eigen::Index>(i)) = grown.patch.surface.F.row(grown.patch.triangles[i]);
    EXPECT_EQ(boundaryLoops(sub).size(), 1u);  // still a disc
}

TEST(GrowRegion, ZeroWidthIsTheRegion) {
    const TriMesh disc = flatDisc(1.0, 16);
    const Region region = buildRegion(disc, circleMarkers(disc, 0.5), RegionOptions{});
    const GrownRegion grown = growRegion(region, 0.0);
    EXPECT_EQ(grown.width, 0.0);
    EXPECT_EQ(grown.patch.triangles, region.triangles);
    EXPECT_EQ(grown.patch.boundaryLoop, region.boundaryLoop);
}

}  // namespace
}  // namespace planner::geometry

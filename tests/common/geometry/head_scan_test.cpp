// The region workflow on the real head scan (skipped where ../shared is absent): markers from
// the left-cheek markups fixture (mm; 1 file unit = 50 mm), snapped, joined, closed, refined.
#include <gtest/gtest.h>

#include <cstring>

#include "planner/geometry/closing.h"
#include "planner/geometry/markups.h"
#include "planner/geometry/refine_region.h"
#include "planner/geometry/snap_to_surface.h"
#include "read_ply_for_tests.h"
#include "region_checks.h"
#include "test_paths.h"

namespace planner::geometry {
namespace {

constexpr double kMmPerUnit = 50.0;

class HeadScan : public ::testing::Test {
protected:
    void SetUp() override {
        const auto path = test::sharedHeadScan();
        if (!path) GTEST_SKIP() << "the shared head scan is not available";
        head = test::readPlyForTests(*path);
        markups = readMarkups(test::sourceDir() + "/tests/fixtures/head-left-cheek.mrk.json");
        for (const auto& p : markups.points) {
            positions.push_back(p.positionMm / kMmPerUnit);
            labels.push_back(p.label);
        }
    }
    TriMesh head;
    Markups markups;
    std::vector<Vec3> positions;
    std::vector<std::string> labels;
};

TEST_F(HeadScan, CheekRegionFromMarkers) {
    const auto markers = snapToSurface(head, positions, 1.0 / kMmPerUnit, labels);
    const Region region = buildRegion(head, markers);
    testing::expectRegionInvariants(head, region);
    // A cheek-sized patch (about 15 cm²; 1 unit² = 25 cm²) near the markers, not the rest of the head.
    EXPECT_GT(region.area, 0.4);
    EXPECT_LT(region.area, 0.9);
    Vec3 centre = Vec3::Zero();
    for (const auto& p : positions) centre += p;
    centre /= static_cast<double>(positions.size());
    for (int v : region.vertices) EXPECT_LT((region.surface.V.row(v).transpose() - centre).norm(), 0.7);
    EXPECT_EQ(region.fixed.size(), region.boundaryLoop.size());
    EXPECT_EQ(region.edgePathSegments, 0);  // every side is a plane section

    const ClosedRegion fan = closeRegion(region, Closing::Fan);
    std::string why;
    EXPECT_TRUE(isClosedManifold(fan.mesh, &why)) << why;
    EXPECT_GT(signedVolume(fan.mesh), 0.0);  // the cheek bulges outwards
    EXPECT_TRUE(isClosedManifold(region.surface, &why)) << why;  // the cut scan is still watertight
}

TEST_F(HeadScan, RefinedCheekKeepsItsVerticesAndReachesTheTarget) {
    const Region region = buildRegion(head, snapToSurface(head, positions, 1.0 / kMmPerUnit, labels));
    const double target = 0.03;  // 1.5 mm
    const Region refined = refineRegion(region, target, 0.1);
    testing::expectRegionInvariants(region.surface, refined);
    ASSERT_GE(refined.surface.V.rows(), region.surface.V.rows());
    EXPECT_EQ(0, std::memcmp(refined.surface.V.data(), region.surface.V.data(),
                             sizeof(double) * 3 * static_cast<size_t>(region.surface.V.rows())));
    for (int t : refined.triangles)
        for (int k = 0; k < 3; ++k)
            ASSERT_LE((refined.surface.V.row(refined.surface.F(t, k)) -
                       refined.surface.V.row(refined.surface.F(t, (k + 1) % 3)))
                          .norm(),
                      target);
    EXPECT_NEAR(refined.area, region.area, 1e-9);
    EXPECT_GT(refined.vertices.size(), 4 * region.vertices.size());
    EXPECT_TRUE(isClosedManifold(refined.surface));
}

TEST_F(HeadScan, MarkerOneMetreAwayIsNamed) {
    positions[2].z() += 1000.0 / kMmPerUnit;
    try {
        snapToSurface(head, positions, 1.0 / kMmPerUnit, labels);
        FAIL();
    } catch (const MarkerError& e) {
        EXPECT_NE(std::string(e.what()).find("\"cheek-3\""), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace planner::geometry

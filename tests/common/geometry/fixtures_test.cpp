// Invariants of the measures over every fixture mesh (the analytic ones and, when present,
// the shared head scan).
#include <gtest/gtest.h>

#include "planner/geometry/area.h"
#include "planner/geometry/boundary_loops.h"
#include "planner/geometry/hausdorff.h"
#include "planner/geometry/is_closed_manifold.h"
#include "planner/geometry/primitives.h"
#include "planner/geometry/subdivide_midpoint.h"
#include "planner/geometry/volume.h"
#include "read_ply_for_tests.h"
#include "test_paths.h"

namespace planner::geometry {
namespace {

struct Named {
    std::string name;
    TriMesh mesh;
    bool closed;
};

std::vector<Named> fixtures() {
    std::vector<Named> out;
    for (int level = 0; level <= 4; ++level) out.push_back({"icosphere " + std::to_string(level), icosphere(level, 1.3), true});
    out.push_back({"disc", flatDisc(2.0, 7), false});
    if (const auto head = test::sharedHeadScan()) out.push_back({"head scan", test::readPlyForTests(*head), true});
    return out;
}

TEST(Fixtures, MeasureInvariants) {
    for (const auto& [name, mesh, closed] : fixtures()) {
        SCOPED_TRACE(name);
        const double area = surfaceArea(mesh);
        EXPECT_NEAR(vertexAreas(mesh).sum(), area, 1e-12 * area);
        EXPECT_EQ(isClosedManifold(mesh), closed);
        EXPECT_EQ(boundaryLoops(mesh).empty(), closed);
        const TriMesh fine = subdivideMidpoint(mesh);
        EXPECT_NEAR(surfaceArea(fine), area, 1e-12 * area);
        EXPECT_EQ(isClosedManifold(fine), closed);
        EXPECT_LT(hausdorffDistance(mesh, fine).max, 1e-12 * std::max(1.0, mesh.V.cwiseAbs().maxCoeff()));
        if (closed) {
            const double volume = signedVolume(mesh);
            EXPECT_GT(volume, 0.0);
            EXPECT_NEAR(signedVolume(fine), volume, 1e-10 * volume);
            TriMesh moved = mesh;
            moved.V.rowwise() += Eigen::RowVector3d(123.0, -45.0, 6.0);
            EXPECT_NEAR(signedVolume(moved), volume, 1e-10 * volume);
        }
    }
}

}  // namespace
}  // namespace planner::geometry

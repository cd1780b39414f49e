#include <gtest/gtest.h>

#include "planner/geometry/adjacency.h"
#include "planner/geometry/boundary_loops.h"
#include "planner/geometry/connected_components.h"
#include "planner/geometry/edges.h"
#include "planner/geometry/is_closed_manifold.h"
#include "planner/geometry/primitives.h"

namespace planner::geometry {
namespace {

TEST(Topology, EulerCharacteristicOfTheFixtures) {
    for (int level = 0; level <= 4; ++level) {
        const TriMesh m = icosphere(level, 1.0);
        EXPECT_EQ(m.V.rows() - static_cast<long>(uniqueEdges(m).size()) + m.F.rows(), 2);
        EXPECT_TRUE(isClosedManifold(m));
        EXPECT_TRUE(boundaryLoops(m).empty());
    }
    const TriMesh disc = flatDisc(1.0, 5);
    EXPECT_EQ(disc.V.rows() - static_cast<long>(uniqueEdges(disc).size()) + disc.F.rows(), 1);
    std::string why;
    EXPECT_FALSE(isClosedManifold(disc, &why));
    EXPECT_NE(why.find("hole"), std::string::npos) << why;
}

TEST(Topology, DiscBoundaryIsTheOuterRingCounterClockwise) {
    const TriMesh disc = flatDisc(1.0, 3);
    const auto loops = boundaryLoops(disc);
    ASSERT_EQ(loops.size(), 1u);
    ASSERT_EQ(loops[0].size(), 18u);
    double signedArea = 0;
    for (size_t i = 0; i < loops[0].size(); ++i) {
        const Vec3 a = disc.V.row(loops[0][i]), b = disc.V.row(loops[0][(i + 1) % loops[0].size()]);
        signedArea += 0.5 * (a.x() * b.y() - b.x() * a.y());
        EXPECT_NEAR(a.norm(), 1.0, 1e-14);
    }
    EXPECT_GT(signedArea, 0);
}

TEST(Topology, AdjacencyAndComponents) {
    TriMesh two = icosphere(1, 1.0);
    const TriMesh second = icosphere(0, 1.0);
    const Eigen::Index n = two.V.rows(), f = two.F.rows();
    two.V.conservativeResize(n + second.V.rows(), 3);
    two.V.bottomRows(second.V.rows()) = second.V;
    two.F.conservativeResize(f + second.F.rows(), 3);
    two.F.bottomRows(second.F.rows()) = second.F.array() + static_cast<int>(n);
    int count = 0;
    const Eigen::VectorXi ids = connectedComponents(two, &count);
    EXPECT_EQ(count, 2);
    EXPECT_EQ(ids(0), 0);
    EXPECT_EQ(ids(n), 1);
    const auto vt = vertexTriangles(two);
    const auto nb = vertexNeighbours(two);
    EXPECT_EQ(vt[0].size(), 5u);  // icosahedron corners keep valence 5
    EXPECT_EQ(nb[0].size(), 5u);
    EXPECT_EQ(vt[n + 3].size(), 5u);
}

TEST(Topology, ClosedManifoldCheckCatchesEachDefect) {
    std::string why;
    TriMesh flipped = icosphere(1, 1.0);
    flipped.F.row(3).reverseInPlace();
    EXPECT_FALSE(isClosedManifold(flipped, &why));
    EXPECT_NE(why.find("direction"), std::string::npos) << why;

    // Two spheres touching at one vertex: watertight, oriented, but a pinched vertex.
    TriMesh pinched = icosphere(0, 1.0);
    const TriMesh other = icosphere(0, 1.0);
    const Eigen::Index n = pinched.V.rows();
    pinched.V.conservativeResize(2 * n, 3);
    pinched.V.bottomRows(n) = other.V;
    pinched.F.conservativeResize(2 * other.F.rows(), 3);
    Triangles shifted = other.F.array() + static_cast<int>(n);
    for (Eigen::Index t = 0; t < shifted.rows(); ++t)
        for (int k = 0; k < 3; ++k)
            if (shifted(t, k) == n) shifted(t, k) = 0;  // glue vertex 0 of both
    pinched.F.bottomRows(other.F.rows()) = shifted;
    EXPECT_FALSE(isClosedManifold(pinched, &why));
    EXPECT_NE(why.find("non-manifold"), std::string::npos) << why;

    TriMesh degenerate = icosphere(0, 1.0);
    degenerate.F(0, 1) = degenerate.F(0, 0);
    EXPECT_FALSE(isClosedManifold(degenerate, &why));
    EXPECT_FALSE(isClosedManifold(TriMesh{}, &why));
}

}  // namespace
}  // namespace planner::geometry

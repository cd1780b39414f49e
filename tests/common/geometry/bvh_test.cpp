#include <gtest/gtest.h>

#include <random>

#include "planner/geometry/bvh.h"
#include "planner/geometry/primitives.h"

namespace planner::geometry {
namespace {

double bruteForceDistance(const TriMesh& m, const Vec3& p) {
    // Dense sampling would be approximate; instead the BVH's own triangle test on every triangle.
    double best = 1e300;
    for (Eigen::Index t = 0; t < m.F.rows(); ++t) {
        TriMesh one;
        one.V.resize(3, 3);
        for (int k = 0; k < 3; ++k) one.V.row(k) = m.V.row(m.F(t, k));
        one.F.resize(1, 3);
        one.F << 0, 1, 2;
        best = std::min(best, TriangleBvh(one).closestPoint(p).distance);
    }
    return best;
}

TEST(Bvh, ClosestPointMatchesBruteForce) {
    const TriMesh m = icosphere(2, 1.0);
    const TriangleBvh bvh(m);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int i = 0; i < 200; ++i) {
        const Vec3 p(u(rng), u(rng), u(rng));
        const ClosestPoint c = bvh.closestPoint(p);
        ASSERT_GE(c.point.triangle, 0);
        EXPECT_NEAR(c.distance, bruteForceDistance(m, p), 1e-12);
        EXPECT_NEAR((c.point.position - p).norm(), c.distance, 1e-12);
        EXPECT_NEAR(c.point.barycentric.sum(), 1.0, 1e-12);
        const Vec3 fromBary = c.point.barycentric(0) * m.V.row(m.F(c.point.triangle, 0)).transpose() +
                              c.point.barycentric(1) * m.V.row(m.F(c.point.triangle, 1)).transpose() +
                              c.point.barycentric(2) * m.V.row(m.F(c.point.triangle, 2)).transpose();
        EXPECT_NEAR((fromBary - c.point.position).norm(), 0.0, 1e-12);
    }
}

TEST(Bvh, SingleTriangleRegions) {
    TriMesh m;
    m.V.resize(3, 3);
    m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
    m.F.resize(1, 3);
    m.F << 0, 1, 2;
    const TriangleBvh bvh(m);
    EXPECT_NEAR(bvh.closestPoint(Vec3(0.2, 0.2, 0.5)).distance, 0.5, 1e-15);  // face
    EXPECT_NEAR(bvh.closestPoint(Vec3(-1, -1, 0)).distance, std::sqrt(2.0), 1e-15);  // vertex
    EXPECT_NEAR(bvh.closestPoint(Vec3(0.5, -2, 0)).distance, 2.0, 1e-15);            // edge
    EXPECT_NEAR(bvh.closestPoint(Vec3(1, 1, 0)).distance, std::sqrt(0.5), 1e-15);    // hypotenuse
}

TEST(Bvh, RayCastsThroughASphere) {
    const TriMesh m = icosphere(4, 2.0);
    const TriangleBvh bvh(m);
    RayHit hit;
    ASSERT_TRUE(bvh.rayCast(Vec3(0.1, 0.2, 10), Vec3(0, 0, -1), hit));
    EXPECT_NEAR(hit.point.position.z(), 2.0, 0.02);
    EXPECT_NEAR(hit.t, 8.0, 0.02);
    const auto all = bvh.rayCastAll(Vec3(0.1, 0.2, 10), Vec3(0, 0, -1));
    ASSERT_EQ(all.size(), 2u);
    EXPECT_NEAR(all[1].point.position.z(), -2.0, 0.02);
    EXPECT_LT(all[0].t, all[1].t);
    EXPECT_FALSE(bvh.rayCast(Vec3(5, 5, 10), Vec3(0, 0, -1), hit));
    EXPECT_FALSE(bvh.rayCast(Vec3(0, 0, 10), Vec3(0, 0, 1), hit));  // pointing away
    // From inside, the first hit is the near wall.
    ASSERT_TRUE(bvh.rayCast(Vec3(0, 0, 0), Vec3(1, 0, 0), hit));
    EXPECT_NEAR(hit.t, 2.0, 0.02);
    EXPECT_TRUE(TriangleBvh().empty());
    EXPECT_EQ(TriangleBvh().closestPoint(Vec3::Zero()).point.triangle, -1);
}

}  // namespace
}  // namespace planner::geometry

// Constraint kernels against finite differences, and their degenerate-input guards.
#include <gtest/gtest.h>

#include "planner/physics/constraints.h"
#include "planner/physics/mesh_edges.h"
#include "planner/physics/test_shapes.h"
#include "planner/physics/vertex_areas.h"
#include "planner/physics/volume.h"

using namespace planner;
using namespace planner::physics;

TEST(DistanceKernel, GradientMatchesFiniteDifferences) {
    const Vec3 p1(0.3, -0.2, 0.5), p2(-0.1, 0.4, 0.2);
    Vec3 g;
    distanceConstraint(p1, p2, 0.1, g);
    const double h = 1e-6;
    for (int c = 0; c < 3; ++c) {
        Vec3 a = p1, b = p1, n;
        a(c) += h, b(c) -= h;
        const double fd = (distanceConstraint(a, p2, 0.1, n) - distanceConstraint(b, p2, 0.1, n)) / (2 * h);
        EXPECT_NEAR(fd, g(c), 1e-8);
    }
}

TEST(DistanceKernel, PbdMeetsTheConstraintAndConservesMomentum) {
    const Vec3 p1(0, 0, 0), p2(2, 0, 0);
    Vec3 d1, d2;
    ASSERT_TRUE(projectDistancePbd(p1, p2, 1.0, 3.0, 1.0, 1.0, d1, d2));
    EXPECT_NEAR(((p1 + d1) - (p2 + d2)).norm(), 1.0, 1e-14);
    EXPECT_NEAR((d1 / 1.0 + d2 / 3.0).norm(), 0.0, 1e-14);  // m1 d1 + m2 d2 = 0
}

TEST(DistanceKernel, XpbdWithZeroComplianceIsPbdAndWithComplianceIsSofter) {
    const Vec3 p1(0, 0, 0), p2(2, 0, 0);
    Vec3 a1, a2, b1, b2;
    double dl;
    projectDistancePbd(p1, p2, 1, 1, 1, 1, a1, a2);
    ASSERT_TRUE(projectDistanceXpbd(p1, p2, 1, 1, 1, 0.0, 0.0, b1, b2, dl));
    EXPECT_NEAR((a1 - b1).norm(), 0.0, 1e-15);
    ASSERT_TRUE(projectDistanceXpbd(p1, p2, 1, 1, 1, 2.0, 0.0, b1, b2, dl));
    EXPECT_NEAR(b1.x(), 0.25, 1e-15);  // dlambda = -C / (w1 + w2 + alpha~) = -1/4
    EXPECT_NEAR(dl, -0.25, 1e-15);
}

TEST(DistanceKernel, ZeroLengthEdgeAndFixedParticlesAreGuarded) {
    Vec3 d1, d2;
    double dl;
    EXPECT_FALSE(projectDistancePbd(Vec3::Zero(), Vec3::Zero(), 1, 1, 0.5, 1, d1, d2));
    EXPECT_TRUE(d1.isZero(0) && d2.isZero(0));
    EXPECT_FALSE(projectDistanceXpbd(Vec3::Zero(), Vec3::Zero(), 1, 1, 0.5, 0.1, 0, d1, d2, dl));
    EXPECT_FALSE(projectDistancePbd(Vec3::Zero(), Vec3::UnitX(), 0, 0, 0.5, 1, d1, d2));
    EXPECT_TRUE(d1.allFinite() && d2.allFinite());
}

TEST(VolumeKernel, SphereVolumeAndTranslationInvariance) {
    const TriMesh s = makeIcosphere(4, 0.5);
    const double exact = 4.0 / 3.0 * M_PI * 0.125;
    EXPECT_NEAR(closedVolume(s.V, s.F), exact, 0.01 * exact);
    Vertices moved = s.V;
    moved.rowwise() += Eigen::RowVector3d(100, -50, 7);
    EXPECT_NEAR(closedVolume(moved, s.F), closedVolume(s.V, s.F), 1e-9);
    EXPECT_NEAR(closedVolume(moved, s.F, Vec3(100, -50, 7)), closedVolume(s.V, s.F), 1e-13);
}

TEST(VolumeKernel, GradientMatchesFiniteDifferences) {
    TriMesh s = makeIcosphere(1, 1.0);
    // Perturb so the test is not helped by symmetry.
    for (Eigen::Index i = 0; i < s.V.rows(); ++i) s.V.row(i) *= 1.0 + 0.1 * std::sin(3.0 * double(i));
    Vertices g;
    const double V = volumeConstraint(s.V, s.F, 0.5, g);
    EXPECT_NEAR(V, closedVolume(s.V, s.F) - 0.5, 1e-14);
    const double h = 1e-6;
    for (Eigen::Index i = 0; i < s.V.rows(); i += 5)
        for (int c = 0; c < 3; ++c) {
            Vertices a = s.V, b = s.V;
            a(i, c) += h, b(i, c) -= h;
            EXPECT_NEAR((closedVolume(a, s.F) - closedVolume(b, s.F)) / (2 * h), g(i, c), 1e-8);
        }
}

TEST(VolumeKernel, PbdStepMeetsALinearisedTargetAndXpbdComplianceSoftens) {
    const TriMesh s = makeIcosphere(2, 1.0);
    const Eigen::VectorXd w = Eigen::VectorXd::Ones(s.V.rows());
    const double target = closedVolume(s.V, s.F) * 1.01;
    Vertices g;
    const double C = volumeConstraint(s.V, s.F, target, g);
    double dl, dlSoft;
    ASSERT_TRUE(volumeDeltaLambda(C, g, w, 0.0, 0.0, 1.0, dl));
    Vertices p = s.V + dl * g;  // w = 1
    EXPECT_LT(std::abs(closedVolume(p, s.F) - target), 1e-2 * std::abs(C));  // one linearised step
    ASSERT_TRUE(volumeDeltaLambda(C, g, w, 10.0, 0.0, 1.0, dlSoft));
    EXPECT_LT(std::abs(dlSoft), std::abs(dl));
}

TEST(VolumeKernel, DegenerateGradientIsGuarded) {
    TriMesh s = makeIcosphere(0, 1.0);
    s.V.setZero();  // every triangle has zero area
    Vertices g;
    const double C = volumeConstraint(s.V, s.F, 1.0, g);
    double dl = 123;
    EXPECT_FALSE(volumeDeltaLambda(C, g, Eigen::VectorXd::Ones(12), 0.0, 0.0, 1.0, dl));
    EXPECT_EQ(dl, 0.0);
}

TEST(MeshKernels, EdgesAreasMasses) {
    const TriMesh s = makeIcosphere(3, 1.0);
    EXPECT_EQ(s.V.rows(), 642);
    EXPECT_EQ(s.F.rows(), 1280);
    EXPECT_EQ(uniqueEdges(s.F).size(), 1920u);
    const Eigen::VectorXd m = massesByArea(s.V, s.F, 2.5);
    EXPECT_NEAR(m.sum(), 2.5, 1e-12);
    EXPECT_NEAR(vertexAreas(s.V, s.F).sum(), 4 * M_PI, 0.02 * 4 * M_PI);
    Triangles degenerate(1, 3);
    degenerate << 0, 0, 1;
    EXPECT_EQ(uniqueEdges(degenerate).size(), 1u);
}

TEST(Fixtures, FanClosedDiscHasZeroVolumeAndFixedBoundary) {
    std::vector<int> fixed;
    const TriMesh d = makeFanClosedDisc(0.02, 10, fixed);
    EXPECT_EQ(d.V.rows(), 1 + 3 * 10 * 11 + 1);
    EXPECT_EQ(int(fixed.size()), 61);
    EXPECT_NEAR(closedVolume(d.V, d.F), 0.0, 1e-18);
    // Closed and consistently oriented: every directed edge has its reverse.
    auto e = uniqueEdges(d.F);
    EXPECT_EQ(long(e.size()) * 2, long(d.F.rows()) * 3);
    // Lifting the patch (not the fan) gives positive volume: outward orientation.
    Vertices lifted = d.V;
    for (Eigen::Index i = 0; i < lifted.rows(); ++i)
        if (std::find(fixed.begin(), fixed.end(), int(i)) == fixed.end()) lifted(i, 2) += 1e-3;
    EXPECT_GT(closedVolume(lifted, d.F), 0.0);
}

// The geometry of comparing two surfaces (signed distance, landmark and ICP alignment, volume
// between different triangulations, the mirror plane) against synthetic truth: the phantom and a
// copy with a known bump (bump_scene.h), moved, remeshed and cropped open.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bump_scene.h"
#include "planner/geometry/graft_retention.h"
#include "planner/geometry/hausdorff.h"
#include "planner/geometry/mirror_plane.h"
#include "planner/geometry/primitives.h"
#include "planner/geometry/region.h"
#include "planner/geometry/rigid_align_icp.h"
#include "planner/geometry/rigid_align_landmarks.h"
#include "planner/geometry/signed_distance_to_surface.h"
#include "planner/geometry/subdivide_midpoint.h"
#include "planner/geometry/volume_between_surfaces.h"

namespace planner::geometry {
namespace {

Region outlineRegion(const TriMesh& mesh, const std::vector<Vec3>& markers) {
    return buildRegion(mesh, snapToSurface(mesh, markers, 5.0), RegionOptions{});
}

// RMS over the vertices where `mask` is 0 of |T(V_i) - W_i|.
double rmsOver(const Vertices& moved, const Vertices& truth, const std::vector<char>& excluded) {
    double sum = 0.0;
    int n = 0;
    for (Eigen::Index v = 0; v < moved.rows(); ++v) {
        if (excluded[static_cast<size_t>(v)]) continue;
        sum += (moved.row(v) - truth.row(v)).squaredNorm();
        ++n;
    }
    return std::sqrt(sum / n);
}

std::vector<char> nearBump(const TriMesh& mesh, const test::BumpScene& s, const RigidTransform& pose = {}) {
    std::vector<char> mask(static_cast<size_t>(mesh.V.rows()), 0);
    for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
        mask[static_cast<size_t>(v)] = (mesh.V.row(v).transpose() - pose.apply(s.centre)).norm() < 1.2 * s.radius;
    return mask;
}

TEST(SignedDistance, SignAndSizeAroundASphere) {
    const TriMesh sphere = icosphere(4, 10.0);
    Vertices p(2, 3);
    p << 0, 0, 15, 3, -2, 5;
    const SignedDistances d = signedDistanceToSurface(p, sphere);
    EXPECT_NEAR(d.distance(0), 5.0, 0.05);
    EXPECT_LT(d.distance(1), 0.0);
    EXPECT_NEAR(d.distance(1), std::sqrt(38.0) - 10.0, 0.05);
    EXPECT_TRUE(d.covered[0] && d.covered[1]);
}

TEST(SignedDistance, BesideAnOpenDiscIsNotCovered) {
    const TriMesh disc = flatDisc(10.0, 8);  // z = 0, facing +z
    Vertices p(3, 3);
    p << 1, 1, 2, 20, 0, 1, 0, 0, -3;
    const SignedDistances d = signedDistanceToSurface(p, disc);
    EXPECT_NEAR(d.distance(0), 2.0, 1e-12);
    EXPECT_TRUE(d.covered[0]);
    EXPECT_FALSE(d.covered[1]);  // its closest point is on the rim, off to the side
    EXPECT_NEAR(d.distance(2), -3.0, 1e-12);
}

TEST(LandmarkAlignment, RecoversAMotionAndRefusesALine) {
    Vertices from(4, 3);
    from << 0, 0, 0, 30, 0, 0, 0, 40, 0, 5, 5, 25;
    RigidTransform motion{Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix(), Vec3(5, -7, 9)};
    const LandmarkAlignment a = rigidAlignLandmarks(from, motion.apply(from));
    EXPECT_LT((a.transform.rotation - motion.rotation).norm(), 1e-12);
    EXPECT_LT((a.transform.translation - motion.translation).norm(), 1e-10);
    EXPECT_LT(a.rmsResidual, 1e-10);
    Vertices line(3, 3);
    line << 0, 0, 0, 1, 1, 1, 2, 2, 2;
    EXPECT_THROW(rigidAlignLandmarks(line, line), std::invalid_argument);
    EXPECT_THROW(rigidAlignLandmarks(from.topRows(2), from.topRows(2)), std::invalid_argument);
    try {
        rigidAlignLandmarks(line, line);
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("one line"), std::string::npos) << e.what();
    }
}

class BumpedPhantom : public ::testing::Test {
protected:
    static void SetUpTestSuite() { scene = new test::BumpScene(test::makeBumpScene()); }
    static void TearDownTestSuite() { delete scene; }
    static test::BumpScene* scene;
};
test::BumpScene* BumpedPhantom::scene = nullptr;

TEST_F(BumpedPhantom, TheBumpIsInsideTheOutlineAndSizeable) {
    const test::BumpScene& s = *scene;
    EXPECT_GT(s.radius, 10.0);
    EXPECT_GT(s.volume, 300.0);  // mm³
    EXPECT_NEAR(s.height.maxCoeff(), 2.0, 0.1);
}

TEST_F(BumpedPhantom, IcpRecoversTheMotionWithTheBumpExcluded) {
    const test::BumpScene& s = *scene;
    const TriMesh moved = s.motion.apply(s.after);
    IcpOptions o;
    o.excluded = nearBump(moved, s, s.motion);
    const IcpResult r = rigidAlignIcp(moved, s.before, o);
    EXPECT_TRUE(r.converged) << r.iterations;
    const Vertices back = r.transform.apply(moved.V);
    EXPECT_LT(rmsOver(back, s.after.V, o.excluded), 0.1);
    EXPECT_LT(rmsOver(back, s.after.V, o.excluded), 1e-3);  // what it actually reaches: the same surface
    EXPECT_LT(r.rmsResidual, 1e-3);
}

TEST_F(BumpedPhantom, IcpAfterRemeshingAndOnAnOpenCrop) {
    const test::BumpScene& s = *scene;
    // Moving: the bumped copy subdivided (another triangulation) and cropped to the face (open).
    const TriMesh finer = subdivideMidpoint(s.after);
    const TriMesh face = test::cropMesh(finer, [](const Vec3& x) { return x.z() > 0.0; });
    const TriMesh fixedFace = test::cropMesh(s.before, [](const Vec3& x) { return x.z() > 15.0; });
    const TriMesh moved = s.motion.apply(face);
    IcpOptions o;
    o.excluded = nearBump(moved, s, s.motion);
    const IcpResult r = rigidAlignIcp(moved, fixedFace, o);
    EXPECT_TRUE(r.converged);
    // Truth: the crop of `finer` before the motion.
    const Vertices back = r.transform.apply(moved.V);
    EXPECT_LT(rmsOver(back, face.V, o.excluded), 0.1);
}

// Noise on the fixed surface tilts its normals; with B's normals alone the rotation drifted 0.4°
// (0.6 mm at the face), with the symmetric normals it stays under 0.1°.
TEST_F(BumpedPhantom, IcpWithNoiseOnTheFixedSurfaceStaysPut) {
    const test::BumpScene& s = *scene;
    std::mt19937 rng(1);
    std::normal_distribution<double> noise(0.0, 0.2);  // mm
    TriMesh noisy = s.after;
    for (Eigen::Index v = 0; v < noisy.V.rows(); ++v)
        for (int k = 0; k < 3; ++k) noisy.V(v, k) += noise(rng);
    IcpOptions o;
    o.excluded = nearBump(s.before, s);
    const IcpResult r = rigidAlignIcp(s.before, noisy, o);
    EXPECT_TRUE(r.converged);
    EXPECT_LT(r.transform.angleRadians() * 180.0 / M_PI, 0.1);
    EXPECT_LT(r.transform.translation.norm(), 0.05);
    EXPECT_NEAR(r.rmsResidual, 0.15, 0.05);  // the noise, seen from the clean surface
}

TEST_F(BumpedPhantom, DistanceMapIsTheBumpHeight) {
    const test::BumpScene& s = *scene;
    for (const TriMesh& reference : {s.before, subdivideMidpoint(s.before)}) {
        const SignedDistances d = signedDistanceToSurface(s.after.V, reference);
        double worst = 0.0;
        for (Eigen::Index v = 0; v < s.after.V.rows(); ++v) worst = std::max(worst, std::abs(d.distance(v) - s.height(v)));
        EXPECT_LT(worst, 0.05);
    }
}

TEST_F(BumpedPhantom, DistanceMapOnAnOpenCrop) {
    const test::BumpScene& s = *scene;
    const TriMesh openA = test::cropMesh(s.before, [](const Vec3& x) { return x.z() > 0.0; });
    const SignedDistances d = signedDistanceToSurface(s.after.V, openA);
    double worst = 0.0;
    int covered = 0, uncoveredBehind = 0;
    for (Eigen::Index v = 0; v < s.after.V.rows(); ++v) {
        if (!d.covered[static_cast<size_t>(v)]) {
            uncoveredBehind += s.after.V(v, 2) < 0.0;
            continue;
        }
        ++covered;
        if (s.after.V(v, 2) > 5.0) worst = std::max(worst, std::abs(d.distance(v) - s.height(v)));
    }
    EXPECT_LT(worst, 0.05);
    EXPECT_GT(covered, 4000);
    EXPECT_GT(uncoveredBehind, 3000);  // the back of the head lies beside the face-only crop
}

TEST_F(BumpedPhantom, VolumeBetweenInsideTheOutline) {
    const test::BumpScene& s = *scene;
    const Region region = outlineRegion(s.before, s.markers);
    // Same triangulation, another one (B subdivided), and A subdivided with its own outline.
    const VolumeBetweenSurfaces same = volumeBetweenSurfaces(region.surface, region.triangles, s.after);
    EXPECT_NEAR(same.volume, s.volume, 0.01 * s.volume);
    EXPECT_EQ(same.uncovered, 0);
    const VolumeBetweenSurfaces remeshed = volumeBetweenSurfaces(region.surface, region.triangles, subdivideMidpoint(s.after));
    EXPECT_NEAR(remeshed.volume, s.volume, 0.01 * s.volume);
    const TriMesh finerBefore = subdivideMidpoint(s.before);
    const Region finerRegion = outlineRegion(finerBefore, s.markers);
    const VolumeBetweenSurfaces finerA = volumeBetweenSurfaces(finerRegion.surface, finerRegion.triangles, s.after);
    EXPECT_NEAR(finerA.volume, s.volume, 0.01 * s.volume);
    // Open crops of both (different borders).
    const TriMesh openB = test::cropMesh(s.after, [](const Vec3& x) { return x.z() > 10.0; });
    const TriMesh openA = test::cropMesh(s.before, [](const Vec3& x) { return x.z() > 0.0; });
    const Region openRegion = outlineRegion(openA, s.markers);
    const VolumeBetweenSurfaces open = volumeBetweenSurfaces(openRegion.surface, openRegion.triangles, openB);
    EXPECT_NEAR(open.volume, s.volume, 0.01 * s.volume);
    // The other way round is the same volume with the other sign.
    const Region onAfter = outlineRegion(s.after, s.markers);
    EXPECT_NEAR(volumeBetweenSurfaces(onAfter.surface, onAfter.triangles, s.before).volume, -s.volume, 0.01 * s.volume);
    std::cout << "bump " << s.volume << " mm3; same " << same.volume << ", B remeshed " << remeshed.volume
              << ", A remeshed " << finerA.volume << ", open " << open.volume << "\n";
}

TEST_F(BumpedPhantom, WhereBEndsInsideTheOutlineNothingIsCounted) {
    const test::BumpScene& s = *scene;
    const Region region = outlineRegion(s.before, s.markers);
    // B cut through the bump's middle: only the part of A's region under what is left of B counts.
    const double cut = s.centre.y();
    const TriMesh half = test::cropMesh(s.after, [cut](const Vec3& x) { return x.y() > cut; });
    const VolumeBetweenSurfaces v = volumeBetweenSurfaces(region.surface, region.triangles, half);
    EXPECT_GT(v.uncovered, 100);
    EXPECT_GT(v.volume, 0.3 * s.volume);
    EXPECT_LT(v.volume, 0.7 * s.volume);
}

TEST_F(BumpedPhantom, TheDeficitOnTheOtherSideAfterMirroring) {
    const test::BumpScene& s = *scene;
    // The phantom itself is symmetric about x = 0.
    const TriMesh reflectedPhantom = reflectMesh(s.before, Plane{Vec3::UnitX(), 0.0});
    EXPECT_LT(hausdorffDistance(reflectedPhantom, s.before).max, 1e-6);
    // The grafted side (left, +x) is the healthy one here: its mirror image shows the right cheek
    // what it lacks. The plane is found automatically, trimmed ICP keeping the bump out.
    IcpOptions o;
    o.keepFraction = 0.9;
    const MirrorPlaneFit fit = mirrorPlaneAutomatic(s.after, Vec3::UnitX(), o);
    EXPECT_GT(std::abs(fit.plane.normal.x()), 0.9999);
    EXPECT_LT(std::abs(fit.plane.offset), 0.1);
    const TriMesh mirrored = reflectMesh(s.after, fit.plane);
    std::vector<Vec3> rightMarkers;
    for (const Vec3& m : s.markers) rightMarkers.push_back(fit.plane.reflect(m));
    const Region right = outlineRegion(s.after, rightMarkers);
    const double deficit = volumeBetweenSurfaces(right.surface, right.triangles, mirrored).volume;
    EXPECT_NEAR(deficit, s.volume, 0.05 * s.volume);
    std::cout << "mirror plane n = " << fit.plane.normal.transpose() << ", offset " << fit.plane.offset
              << " mm; deficit " << deficit << " mm3 of " << s.volume << "\n";
}

TEST_F(BumpedPhantom, MirrorPlaneFromLandmarkPairs) {
    const test::BumpScene& s = *scene;
    Vertices left(static_cast<Eigen::Index>(s.markers.size()), 3), right = left;
    for (size_t i = 0; i < s.markers.size(); ++i) {
        left.row(static_cast<Eigen::Index>(i)) = s.markers[i].transpose();
        right.row(static_cast<Eigen::Index>(i)) = Plane{Vec3::UnitX(), 0.0}.reflect(s.markers[i]).transpose();
    }
    const Plane p = mirrorPlaneFromLandmarks(left, right);
    EXPECT_NEAR(p.normal.x(), 1.0, 1e-12);
    EXPECT_NEAR(p.offset, 0.0, 1e-9);
}

TEST(GraftRetention, PercentOfTheInjected) {
    const GraftRetention r = graftRetention(4.5, 10.0);
    EXPECT_DOUBLE_EQ(r.retainedVolume, 4.5);
    EXPECT_DOUBLE_EQ(r.percent, 45.0);
    EXPECT_THROW(graftRetention(1.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace planner::geometry

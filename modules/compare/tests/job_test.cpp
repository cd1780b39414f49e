// The comparison end to end on synthetic truth (bump_scene.h): the phantom and a copy with a
// known bump, moved by a known rigid motion, remeshed, cropped open, mirrored.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "bump_scene.h"
#include "logic/compare_job.h"
#include "planner/geometry/mirror_plane.h"
#include "planner/geometry/subdivide_midpoint.h"
#include "numbers.h"
#include "to_dm.h"

namespace planner::compare {
namespace {

using planner::test::kDmPerMm;
using planner::test::toDm;

class CompareJob : public ::testing::Test {
protected:
    static void SetUpTestSuite() { scene = new test::BumpScene(test::makeBumpScene()); }
    static void TearDownTestSuite() { delete scene; }
    static test::BumpScene* scene;
    std::atomic<bool> cancel{false};
};
test::BumpScene* CompareJob::scene = nullptr;

// Aligned B (mm) against the truth (the unmoved bumped copy): RMS over the vertices away from the bump.
double rmsAwayFromBump(const TriMesh& alignedDm, const TriMesh& truthMm, const test::BumpScene& s) {
    double sum = 0.0;
    int n = 0;
    for (Eigen::Index v = 0; v < truthMm.V.rows(); ++v) {
        if ((truthMm.V.row(v).transpose() - s.centre).norm() < 1.2 * s.radius) continue;
        sum += (alignedDm.V.row(v) / kDmPerMm - truthMm.V.row(v)).squaredNorm();
        ++n;
    }
    return std::sqrt(sum / n);
}

TEST_F(CompareJob, MovedBumpedCopyIsAlignedMeasuredAndItsVolumeFound) {
    const test::BumpScene& s = *scene;
    CompareInput in;
    in.aDm = toDm(s.before);
    in.bDm = toDm(s.motion.apply(s.after));
    in.outlineDm = toDm(s.markers);
    in.injectedCm3 = 2.0 * s.volume / 1000.0;  // half of it retained
    const CompareResult r = runCompare(in, cancel);
    EXPECT_TRUE(r.converged);
    EXPECT_LT(rmsAwayFromBump(r.bAlignedDm, s.after, s), 0.1);
    EXPECT_LT(r.report["alignment"]["icp_rms_mm"].get<double>(), 0.1);
    const double volume = r.report["volume_between_cm3"].get<double>() * 1000.0;
    EXPECT_NEAR(volume, s.volume, 0.01 * s.volume);
    EXPECT_NEAR(r.report["follow_up"]["retention_percent"].get<double>(), 50.0, 0.5);
    // The map: B's vertex i moved by height(i) along the normal.
    double worst = 0.0;
    for (size_t i = 0; i < r.distanceMm.size(); ++i) worst = std::max(worst, std::abs(r.distanceMm[i] - s.height(static_cast<Eigen::Index>(i))));
    EXPECT_LT(worst, 0.05);
    EXPECT_NEAR(r.report["distance"]["inside_outline"]["max_mm"].get<double>(), s.height.maxCoeff(), 0.05);
    EXPECT_EQ(r.report["distance"]["uncovered_vertices"].get<long long>(), 0);
    std::cout << "volume " << volume << " mm3 of " << s.volume << "; map error max " << worst << " mm; ICP rms "
              << r.report["alignment"]["icp_rms_mm"] << " mm, " << r.report["alignment"]["icp_iterations"] << " iterations\n";
}

// The same on the real head scan (skipped where ../shared is absent): an open, irregular scan.
TEST(CompareJobHeadScan, MovedBumpedCopyIsAlignedMeasuredAndItsVolumeFound) {
    const auto path = planner::test::sharedHeadScan();
    if (!path) GTEST_SKIP() << "the shared head scan is not available";
    const planner::test::BumpScene s = planner::test::makeBumpScene(
        2.0, 0.85, *path, planner::test::sourceDir() + "/tests/fixtures/head-left-cheek.mrk.json", 50.0);
    std::atomic<bool> cancel{false};
    CompareInput in;
    in.aDm = toDm(s.before);
    in.bDm = toDm(s.motion.apply(s.after));
    in.outlineDm = toDm(s.markers);
    const CompareResult r = runCompare(in, cancel);
    EXPECT_TRUE(r.converged);
    EXPECT_LT(rmsAwayFromBump(r.bAlignedDm, s.after, s), 0.1);
    const double volume = r.report["volume_between_cm3"].get<double>() * 1000.0;
    EXPECT_NEAR(volume, s.volume, 0.01 * s.volume);
    double worst = 0.0;
    for (size_t i = 0; i < r.distanceMm.size(); ++i)
        if (r.covered[i]) worst = std::max(worst, std::abs(r.distanceMm[i] - s.height(static_cast<Eigen::Index>(i))));
    EXPECT_LT(worst, 0.05);
    std::cout << "head scan: volume " << volume << " mm3 of " << s.volume << "; map error max " << worst
              << " mm; aligned RMS " << rmsAwayFromBump(r.bAlignedDm, s.after, s) << " mm\n";
}

// Mirror on the real head scan: the bump on the left cheek is found as the right cheek's deficit,
// once the scan's own asymmetry there (the same measure without the bump) is subtracted.
TEST(CompareJobHeadScan, MirrorFindsTheGraftAsADeficitOnTheOtherSide) {
    const auto path = planner::test::sharedHeadScan();
    if (!path) GTEST_SKIP() << "the shared head scan is not available";
    const planner::test::BumpScene s = planner::test::makeBumpScene(
        3.0, 0.85, *path, planner::test::sourceDir() + "/tests/fixtures/head-left-cheek.mrk.json", 50.0);
    std::atomic<bool> cancel{false};
    const geometry::MirrorPlaneFit plane = geometry::mirrorPlaneAutomatic(s.before, Vec3::UnitX());
    std::vector<Vec3> right;
    for (const Vec3& m : s.markers) right.push_back(plane.plane.reflect(m));
    auto deficit = [&](const TriMesh& mm) {
        CompareInput in;
        in.aDm = toDm(mm);
        in.mirror = true;
        in.outlineDm = toDm(right);
        return runCompare(in, cancel).report["deficit_cm3"].get<double>() * 1000.0;
    };
    const double natural = deficit(s.before), grafted = deficit(s.after);
    EXPECT_NEAR(grafted - natural, s.volume, 0.05 * s.volume);
    std::cout << "head scan mirror: deficit " << grafted << " - natural " << natural << " = " << grafted - natural
              << " mm3; the bump " << s.volume << " mm3\n";
}

TEST_F(CompareJob, RemeshedAndOpenCropsGiveTheSameNumbers) {
    const test::BumpScene& s = *scene;
    const TriMesh finer = geometry::subdivideMidpoint(s.after);
    const TriMesh openB = test::cropMesh(finer, [](const Vec3& x) { return x.z() > 10.0; });
    const TriMesh openA = test::cropMesh(s.before, [](const Vec3& x) { return x.z() > 0.0; });
    CompareInput in;
    in.aDm = toDm(openA);
    in.bDm = toDm(s.motion.apply(openB));
    in.outlineDm = toDm(s.markers);
    const CompareResult r = runCompare(in, cancel);
    EXPECT_TRUE(r.converged);
    const double volume = r.report["volume_between_cm3"].get<double>() * 1000.0;
    EXPECT_NEAR(volume, s.volume, 0.01 * s.volume);
    // Every vertex of B back where it was before the motion, to 0.1 mm (the crop keeps B's order).
    double worst = 0.0;
    for (Eigen::Index v = 0; v < openB.V.rows(); ++v) {
        if ((openB.V.row(v).transpose() - s.centre).norm() < 1.2 * s.radius) continue;
        worst = std::max(worst, (r.bAlignedDm.V.row(v) / kDmPerMm - openB.V.row(v)).norm());
    }
    EXPECT_LT(worst, 0.1);
    // A's crop is wider than B's: A lies under every vertex of B.
    EXPECT_EQ(r.report["distance"]["uncovered_vertices"].get<long long>(), 0);
    // The map: zero away from the bump, the bump's top at its centre.
    EXPECT_LT(r.report["distance"]["everywhere"]["min_mm"].get<double>(), 0.05);
    EXPECT_GT(r.report["distance"]["everywhere"]["min_mm"].get<double>(), -0.05);
    EXPECT_NEAR(r.report["distance"]["everywhere"]["max_mm"].get<double>(), s.height.maxCoeff(), 0.05);
    std::cout << "open, remeshed: volume " << volume << " mm3 of " << s.volume << "\n";
}

TEST_F(CompareJob, MirrorFindsTheGraftAsADeficitOnTheOtherSide) {
    const test::BumpScene& s = *scene;
    CompareInput in;
    in.aDm = toDm(s.after);  // grafted left cheek; the right one lacks it
    in.mirror = true;
    std::vector<Vec3> right;
    for (const Vec3& m : s.markers) right.push_back(geometry::Plane{Vec3::UnitX(), 0.0}.reflect(m));
    in.outlineDm = toDm(right);
    const CompareResult r = runCompare(in, cancel);
    const double deficit = r.report["deficit_cm3"].get<double>() * 1000.0;
    EXPECT_NEAR(deficit, s.volume, 0.05 * s.volume);
    EXPECT_LT(std::abs(r.report["mirror"]["plane_offset_mm"].get<double>()), 0.5);
    std::cout << "mirror deficit " << deficit << " mm3 of " << s.volume << "\n";
}

// The plane from symmetric landmark pairs instead of ICP: six points on the left of the face and
// their partners on the right, the graft found as the deficit. Picked by hand (1 mm off each),
// the pairs' own disagreement is reported: the deficit is sensitive to the plane (a 0.1 mm shift
// of a 25 cm² outline is 250 mm³), so the report says how far to trust it.
TEST_F(CompareJob, MirrorPlaneFromLandmarkPairs) {
    const test::BumpScene& s = *scene;
    CompareInput in;
    in.aDm = toDm(s.after);
    in.mirror = true;
    in.mirrorFromLandmarks = true;
    const geometry::Plane truth{Vec3::UnitX(), 0.0};
    for (const Vec3& m : s.markers) in.outlineDm.push_back(truth.reflect(m) * kDmPerMm);
    for (Eigen::Index v = 0; v < s.before.V.rows() && in.landmarksADm.size() < 6; v += 311) {
        const Vec3 p = s.before.V.row(v).transpose();
        if (p.x() < 20.0 || (p - s.centre).norm() < 2.0 * s.radius) continue;  // one side, off the graft
        in.landmarksADm.push_back(p * kDmPerMm);
        in.landmarksBDm.push_back(truth.reflect(p) * kDmPerMm);
    }
    ASSERT_EQ(in.landmarksADm.size(), 6u);
    const CompareResult r = runCompare(in, cancel);
    EXPECT_EQ(r.report["mirror"]["plane_from"], "landmarks");
    EXPECT_EQ(r.report["mirror"]["landmark_pairs"], 6);
    EXPECT_LT(r.report["mirror"]["landmark_pair_rms_mm"].get<double>(), 1e-9);
    EXPECT_LT(std::abs(r.report["mirror"]["plane_offset_mm"].get<double>()), 1e-9);
    const double deficit = r.report["deficit_cm3"].get<double>() * 1000.0;
    EXPECT_NEAR(deficit, s.volume, 0.05 * s.volume);
    for (size_t k = 0; k < in.landmarksBDm.size(); ++k) in.landmarksBDm[k].y() += (k % 2 ? 1.0 : -1.0) * kDmPerMm;
    const CompareResult noisy = runCompare(in, cancel);
    EXPECT_NEAR(noisy.report["mirror"]["landmark_pair_rms_mm"].get<double>(), 1.0, 0.2);
    std::cout << "mirror from landmark pairs: deficit " << deficit << " mm3 of " << s.volume << "; with 1 mm picking error "
              << noisy.report["deficit_cm3"].get<double>() * 1000.0 << " mm3, pairs disagree by "
              << noisy.report["mirror"]["landmark_pair_rms_mm"] << " mm RMS\n";
    in.landmarksBDm.pop_back();
    EXPECT_THROW(runCompare(in, cancel), std::invalid_argument);
}

TEST_F(CompareJob, LandmarksAloneAndTheirRefusals) {
    const test::BumpScene& s = *scene;
    CompareInput in;
    in.aDm = toDm(s.before);
    in.bDm = toDm(s.motion.apply(s.after));
    in.align = Align::Landmarks;
    // Four points away from the bump, exactly paired.
    for (Eigen::Index v : {0, 2000, 5000, 9000}) {
        const Vec3 p = s.after.V.row(v).transpose();
        in.landmarksADm.push_back(p * kDmPerMm);
        in.landmarksBDm.push_back(s.motion.apply(p) * kDmPerMm);
    }
    const CompareResult r = runCompare(in, cancel);
    EXPECT_LT(r.report["alignment"]["landmark_rms_mm"].get<double>(), 1e-6);
    EXPECT_LT(rmsAwayFromBump(r.bAlignedDm, s.after, s), 1e-6);
    in.landmarksBDm.pop_back();
    EXPECT_THROW(runCompare(in, cancel), std::invalid_argument);
}

// B in a frame far from A's (another scanner's origin: 1 m off, turned 35 degrees), landmarks
// picked by hand (1.5 mm off each), then ICP: ICP's rotations are linearised about A where the
// landmark start put it, not about A's own centroid a metre away, and it converges to the motion.
TEST_F(CompareJob, LandmarksThenIcpFromAFarFrame) {
    const test::BumpScene& s = *scene;
    geometry::RigidTransform far;
    far.rotation = Eigen::AngleAxisd(35.0 * M_PI / 180.0, Vec3(0.2, 1.0, -0.1).normalized()).toRotationMatrix();
    far.translation = Vec3(800.0, -300.0, 600.0);
    CompareInput in;
    in.aDm = toDm(s.before);
    in.bDm = toDm(far.apply(s.after));
    in.outlineDm = toDm(s.markers);
    in.align = Align::LandmarksThenIcp;
    const Vec3 offsets[] = {{1.5, 0, 0}, {0, -1.5, 0}, {0, 0, 1.5}, {-1, 1, 0}};
    int k = 0;
    for (Eigen::Index v : {0, 2000, 5000, 9000}) {
        const Vec3 p = s.after.V.row(v).transpose();
        in.landmarksADm.push_back(p * kDmPerMm);
        in.landmarksBDm.push_back((far.apply(p) + offsets[k++]) * kDmPerMm);
    }
    const CompareResult r = runCompare(in, cancel);
    EXPECT_TRUE(r.converged);
    EXPECT_GT(r.report["alignment"]["landmark_rms_mm"].get<double>(), 0.5);  // the start is off
    EXPECT_LT(rmsAwayFromBump(r.bAlignedDm, s.after, s), 0.1);
    EXPECT_NEAR(r.report["volume_between_cm3"].get<double>() * 1000.0, s.volume, 0.01 * s.volume);
    EXPECT_LE(r.report["alignment"]["icp_iterations"].get<int>(), 30);
    std::cout << "far frame: landmarks " << r.report["alignment"]["landmark_rms_mm"] << " mm RMS, then ICP "
              << r.report["alignment"]["icp_iterations"] << " iterations, aligned RMS " << rmsAwayFromBump(r.bAlignedDm, s.after, s)
              << " mm\n";
}

TEST_F(CompareJob, CancelStopsAtOnce) {
    const test::BumpScene& s = *scene;
    CompareInput in;
    in.aDm = toDm(s.before);
    in.bDm = toDm(s.after);
    cancel = true;
    EXPECT_THROW(runCompare(in, cancel), Cancelled);
}

}  // namespace
}  // namespace planner::compare

// The "Done when" of issue 13 on what the module was not tuned on: the graft on the RIGHT cheek
// (the fixtures outline the left one; here their mirror image), the shared head scan as well as
// the phantom, B remeshed (1->4 midpoint subdivision, another topology) and both surfaces cropped
// open (face-only scans), moved by a motion other than bump_scene.h's. Each case checks the
// alignment (<= 0.1 mm RMS away from the bump), the volume between (1 %), the map per vertex
// (0.05 mm) and the mirror deficit (5 %), and prints what it measured.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "bump_scene.h"
#include "logic/compare_job.h"
#include "planner/geometry/edges.h"
#include "planner/geometry/mirror_plane.h"
#include "planner/geometry/subdivide_midpoint.h"
#include "to_dm.h"

namespace planner::compare {
namespace {

using planner::test::kDmPerMm;
using planner::test::toDm;

struct Case {
    const char* name;
    std::string mesh;            // empty: the phantom
    std::string leftMarkers;     // the fixture (left cheek), mm
    double mmPerUnit;
    double cropFrontMm;          // B keeps the triangles with z > this; A every triangle reaching there (A under all of B)
};

// The triangles of `mesh` whose corners all (or, with `any`, some) pass `keep`, and for each
// kept vertex its row in `mesh`.
template <class Keep>
TriMesh cropKeepingRows(const TriMesh& mesh, Keep&& keep, std::vector<int>& from, bool any = false) {
    std::vector<int> index(static_cast<size_t>(mesh.V.rows()), -1);
    std::vector<Eigen::RowVector3i> faces;
    from.clear();
    for (Eigen::Index t = 0; t < mesh.F.rows(); ++t) {
        int passing = 0;
        for (int c = 0; c < 3; ++c) passing += keep(Vec3(mesh.V.row(mesh.F(t, c)).transpose())) ? 1 : 0;
        if (passing < (any ? 1 : 3)) continue;
        Eigen::RowVector3i f;
        for (int c = 0; c < 3; ++c) {
            int& id = index[static_cast<size_t>(mesh.F(t, c))];
            if (id < 0) {
                id = static_cast<int>(from.size());
                from.push_back(mesh.F(t, c));
            }
            f(c) = id;
        }
        faces.push_back(f);
    }
    TriMesh out;
    out.V.resize(static_cast<Eigen::Index>(from.size()), 3);
    out.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
    for (size_t i = 0; i < from.size(); ++i) out.V.row(static_cast<Eigen::Index>(i)) = mesh.V.row(from[i]);
    for (size_t i = 0; i < faces.size(); ++i) out.F.row(static_cast<Eigen::Index>(i)) = faces[i];
    return out;
}

// The fixture's outline reflected to the right cheek, written beside the build (never committed).
std::string rightCheekMarkers(const Case& c, const geometry::Plane& planeMm) {
    geometry::Markups m = geometry::readMarkups(c.leftMarkers);
    for (auto& p : m.points) p.positionMm = planeMm.reflect(p.positionMm);
    const auto dir = std::filesystem::path(PLANNER_BINARY_DIR) / "compare-untuned";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / (std::string(c.name) + "-right-cheek.mrk.json")).string();
    geometry::writeMarkups(path, m);
    return path;
}

// gtest names the case by this, not by its bytes.
void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

class CompareUntuned : public ::testing::TestWithParam<Case> {};

TEST_P(CompareUntuned, RightCheekRemeshedOpenCropsAndMirror) {
    const Case& c = GetParam();
    std::string mesh = c.mesh;
    if (mesh == "head") {
        const auto path = planner::test::sharedHeadScan();
        if (!path) GTEST_SKIP() << "the shared head scan is not available";
        mesh = *path;
    }
    TriMesh raw = planner::test::readPlyForTests(mesh.empty() ? planner::test::phantomHead() : mesh);
    raw.V *= c.mmPerUnit;
    const geometry::Plane plane = geometry::mirrorPlaneAutomatic(raw, Vec3::UnitX()).plane;
    const planner::test::BumpScene s = planner::test::makeBumpScene(2.0, 0.85, mesh, rightCheekMarkers(c, plane), c.mmPerUnit);
    ASSERT_GT(s.volume, 50.0) << "no bump on the right cheek";
    ASSERT_LT(plane.signedDistance(s.centre), 0.0) << "the bump is not on the other side of the plane from the fixture";

    // B: the bumped copy remeshed, its truth per vertex (a midpoint: the mean of its edge's ends).
    const TriMesh finer = geometry::subdivideMidpoint(s.after);
    std::vector<double> truth(static_cast<size_t>(finer.V.rows()));
    for (Eigen::Index v = 0; v < s.after.V.rows(); ++v) truth[static_cast<size_t>(v)] = s.height(v);
    const auto edges = geometry::uniqueEdges(s.after.F);
    for (size_t e = 0; e < edges.size(); ++e)
        truth[static_cast<size_t>(s.after.V.rows()) + e] = 0.5 * (s.height(edges[e][0]) + s.height(edges[e][1]));
    std::vector<int> fromB, fromA;
    const TriMesh openB = cropKeepingRows(finer, [&](const Vec3& x) { return x.z() > c.cropFrontMm; }, fromB);
    // The scan's neck cap has triangles 30 mm long: B's children of one may all pass, the parent not.
    const TriMesh openA = cropKeepingRows(s.before, [&](const Vec3& x) { return x.z() > c.cropFrontMm; }, fromA, true);
    geometry::RigidTransform motion;
    motion.rotation = Eigen::AngleAxisd(5.0 * M_PI / 180.0, Vec3(-0.6, 0.3, 1.0).normalized()).toRotationMatrix();
    motion.translation = Vec3(-6.0, 4.0, 7.0);

    std::atomic<bool> cancel{false};
    CompareInput in;
    in.aDm = toDm(openA);
    in.bDm = toDm(motion.apply(openB));
    in.outlineDm = toDm(s.markers);
    const CompareResult r = runCompare(in, cancel);
    EXPECT_TRUE(r.converged);
    double sum = 0.0, worstMap = 0.0;
    int n = 0;
    for (Eigen::Index v = 0; v < openB.V.rows(); ++v) {
        const size_t i = static_cast<size_t>(v);
        if (r.covered[i]) worstMap = std::max(worstMap, std::abs(r.distanceMm[i] - truth[static_cast<size_t>(fromB[i])]));
        if ((openB.V.row(v).transpose() - s.centre).norm() < 1.2 * s.radius) continue;
        sum += (r.bAlignedDm.V.row(v) / kDmPerMm - openB.V.row(v)).squaredNorm();
        ++n;
    }
    const double rms = std::sqrt(sum / n);
    const double volume = r.report["volume_between_cm3"].get<double>() * 1000.0;
    EXPECT_LT(rms, 0.1);
    EXPECT_NEAR(volume, s.volume, 0.01 * s.volume);
    EXPECT_LT(worstMap, 0.05);
    EXPECT_EQ(r.report["distance"]["uncovered_vertices"].get<long long>(), 0);

    // Mirror: the right-cheek graft is the left cheek's deficit (the fixture's own outline), on
    // the open crop, less the face's natural asymmetry there (0 on the phantom, not on the scan).
    const TriMesh openAfter = cropKeepingRows(s.after, [&](const Vec3& x) { return x.z() > c.cropFrontMm; }, fromA);
    const TriMesh openBefore = cropKeepingRows(s.before, [&](const Vec3& x) { return x.z() > c.cropFrontMm; }, fromA);
    std::vector<Vec3> left;
    for (const Vec3& m : s.markers) left.push_back(plane.reflect(m));
    auto deficit = [&](const TriMesh& face) {
        CompareInput mi;
        mi.aDm = toDm(face);
        mi.mirror = true;
        mi.outlineDm = toDm(left);
        return runCompare(mi, cancel).report["deficit_cm3"].get<double>() * 1000.0;
    };
    const double grafted = deficit(openAfter), natural = deficit(openBefore);
    EXPECT_NEAR(grafted - natural, s.volume, 0.05 * s.volume);
    std::cout << c.name << " right cheek, B remeshed (" << openB.V.rows() << " vertices), open crops: aligned RMS " << rms
              << " mm; volume " << volume << " mm3 of " << s.volume << " (" << 100.0 * (volume - s.volume) / s.volume
              << " %); map error max " << worstMap << " mm; mirror deficit " << grafted << " - natural " << natural << " = "
              << grafted - natural << " mm3 (" << 100.0 * (grafted - natural - s.volume) / s.volume << " %)\n";
}

INSTANTIATE_TEST_SUITE_P(
    Faces, CompareUntuned,
    ::testing::Values(Case{"phantom", "", planner::test::sourceDir() + "/resources/models/phantom-left-cheek.mrk.json", 1.0, 0.0},
                      Case{"head", "head", planner::test::sourceDir() + "/tests/fixtures/head-left-cheek.mrk.json", 50.0, 0.0}),
    [](const ::testing::TestParamInfo<Case>& param) { return std::string(param.param.name); });

}  // namespace
}  // namespace planner::compare

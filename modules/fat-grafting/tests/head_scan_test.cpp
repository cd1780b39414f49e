// The acceptance case on the shared head scan (skipped where ../shared is absent):
// --units dm --scale 0.5, the left-cheek marker fixture, 10 cm³.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "fake_host.h"
#include "logic/fat_grafting_logic.h"
#include "logic/unit_conversion.h"
#include "planner/geometry/bvh.h"
#include "planner/geometry/volume.h"
#include "planner/io/mesh_io.h"
#include "test_paths.h"
#include "test_scenes.h"

using namespace planner;
using namespace planner::fat_grafting;
using namespace planner::fat_grafting::test;

namespace {

struct HeadRun {
    FakeHost host;
    FatGraftingLogic logic{host};
    TriMesh input;
    std::string inputId;
    Json done;
};

void runOnHead(HeadRun& run, const std::string& scan, const Json& params) {
    io::ImportOptions options;
    options.unit = LengthUnit::Decimetre;
    options.scale = 0.5;
    run.input = io::readMesh(scan, options).mesh;
    run.inputId = run.host.add("head", run.input,
                               {{"source", {{"path", scan}, {"unit", "dm"}, {"scale", 0.5}, {"to_dm", 0.5}}}});
    run.logic.call("select_model", {{"model_id", run.inputId}});
    run.logic.call("markers.load", {{"path", planner::test::sourceDir() + "/tests/fixtures/head-left-cheek.mrk.json"}});
    run.logic.call("params.set", params);
    run.logic.call("region.confirm", Json::object());
    std::size_t from = 0;
    const Json ready = run.host.waitFor("region.ready", 120, &from);
    ASSERT_TRUE(ready.is_object()) << run.logic.stateJson()["error"];
    run.logic.call("simulate.start", Json::object());
    ASSERT_TRUE(run.host.waitIdle(run.logic, 300));
    for (const auto& e : run.host.events)
        if (e.value("type", "") == "completed" || e.value("type", "") == "error") run.done = e;
}

}  // namespace

TEST(HeadScan, TenCm3IntoTheLeftCheek) {
    const auto scan = planner::test::sharedHeadScan();
    if (!scan) GTEST_SKIP() << "the shared head scan is absent";
    HeadRun run;
    runOnHead(run, *scan, {{"volume_cm3", 10.0}});
    ASSERT_EQ(run.done.value("type", ""), "completed") << run.done.dump();
    const Json report = run.done["report"];
    const sdk::Model& result = run.host.model(run.done["result_model_id"]);

    // Independent of the module: the closed-mesh volume of the whole head, result minus input.
    const double dV = units::dm3ToCm3(geometry::signedVolume(result.mesh) - geometry::signedVolume(run.input));
    EXPECT_NEAR(dV, 10.0, 0.01) << report.dump(1);

    // Only the patch (the region and its feathering band) left the surface; the remeshed rim may
    // slide scan vertices along it, and nothing far from the outline moved at all.
    const Json region = report["region"];
    const geometry::TriangleBvh surface(run.input);
    Vec3 centre = Vec3::Zero();
    for (const auto& m : report["markers"]) centre += Vec3(m["position_dm"][0], m["position_dm"][1], m["position_dm"][2]);
    centre /= static_cast<double>(report["markers"].size());
    int offSurface = 0, movedFar = 0;
    for (Eigen::Index i = 0; i < run.input.vertexCount(); ++i) {
        if (result.mesh.V.row(i) == run.input.V.row(i)) continue;
        const Vec3 x = result.mesh.V.row(i).transpose();
        if (surface.closestPoint(x).distance > 1e-6) ++offSurface;  // 0.1 µm
        if ((x - centre).norm() > 0.5) ++movedFar;                // 5 cm
    }
    EXPECT_GT(offSurface, 0);
    EXPECT_LE(offSurface, region["patch_vertices"].get<int>());
    EXPECT_EQ(movedFar, 0);
    EXPECT_EQ(run.host.model(run.inputId).mesh.V, run.input.V);
    Json shown = report;
    shown["region"].erase("outline_loop_mm");  // ~120 points each: not for a log
    shown["region"].erase("outline_curve_mm");
    std::cout << "head scan, 10 cm3: " << shown.dump() << "\n";
}

TEST(HeadScan, ExportGoesBackToTheFileUnit) {
    const auto scan = planner::test::sharedHeadScan();
    if (!scan) GTEST_SKIP() << "the shared head scan is absent";
    HeadRun run;
    runOnHead(run, *scan, {{"volume_cm3", 10.0}});
    ASSERT_EQ(run.done.value("type", ""), "completed") << run.done.dump();
    namespace fs = std::filesystem;
    const fs::path out = tempPath("head-export");
    fs::remove_all(out);
    run.logic.call("export", {{"out", out.string()}});
    // Read both files the same way: the difference is the injected volume.
    io::ImportOptions options;
    options.unit = LengthUnit::Decimetre;
    options.scale = 0.5;
    const TriMesh before = io::readMesh(*scan, options).mesh;
    const TriMesh after = io::readMesh((out / "result.ply").string(), options).mesh;
    const double dV = units::dm3ToCm3(geometry::signedVolume(after) - geometry::signedVolume(before));
    EXPECT_NEAR(dV, 10.0, 0.01);
    for (Eigen::Index i = 0; i < before.vertexCount(); i += 97)
        if (run.host.model(run.done["result_model_id"]).mesh.V.row(i) == before.V.row(i)) {
            EXPECT_EQ(after.V.row(i), before.V.row(i)) << "vertex " << i;
        }
}

// The logic driven through its commands with a fake host: the steps, the worker's events, the
// result model with its per-vertex distances, the mirror's suggested volume, cancel, refusals.
#include <gtest/gtest.h>

#include <stdlib.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "bump_scene.h"
#include "fake_host.h"
#include "planner/units.h"

namespace planner::compare {
namespace {


Json pointsDm(const std::vector<Vec3>& mm) {
    Json out = Json::array();
    for (const Vec3& p : mm) out.push_back({p.x() * kDmPerMm, p.y() * kDmPerMm, p.z() * kDmPerMm});
    return out;
}

class CompareModuleLogic : public ::testing::Test {
protected:
    static void SetUpTestSuite() { scene = new planner::test::BumpScene(planner::test::makeBumpScene()); }
    static void TearDownTestSuite() { delete scene; }
    void SetUp() override {
        const Json source{{"source", {{"unit", "mm"}, {"scale", 1.0}}}};
        a = host.add("before", TriMesh{scene->before.V * kDmPerMm, scene->before.F}, source);
        b = host.add("after", TriMesh{scene->motion.apply(scene->after).V * kDmPerMm, scene->after.F}, source);
    }
    static planner::test::BumpScene* scene;
    compare::test::FakeHost host;
    CompareLogic logic{host};
    std::string a, b;
};
planner::test::BumpScene* CompareModuleLogic::scene = nullptr;

TEST_F(CompareModuleLogic, StepsToAResultModelWithItsDistances) {
    EXPECT_EQ(logic.call("state", {})["step"], 1);
    EXPECT_THROW(logic.call("compare.start", {}), UserError);  // no models yet
    logic.call("select", {{"a", a}, {"b", b}});
    logic.call("markers.set", {{"positions", pointsDm(scene->markers)}});
    logic.call("params.set", {{"injected_cm3", 1.8}});
    logic.call("compare.start", {});
    EXPECT_TRUE(logic.busy());
    EXPECT_THROW(logic.call("select", {{"a", a}, {"b", b}}), UserError);  // busy
    const Json done = host.waitFor("completed", 60);
    ASSERT_FALSE(done.is_null());
    ASSERT_TRUE(host.waitIdle(logic));
    EXPECT_GE(host.count("progress"), 3u);
    const Json report = done["report"];
    EXPECT_NEAR(report["volume_between_cm3"].get<double>() * 1000.0, scene->volume, 0.01 * scene->volume);
    EXPECT_TRUE(report.contains("follow_up"));
    // The result model: B in A's frame, and a view.show that colours it by its distances.
    const std::string id = done["result_model_id"];
    EXPECT_EQ(host.model(id).mesh.V.rows(), scene->after.V.rows());
    EXPECT_EQ(host.model(id).metadata["source"]["unit"], "mm");
    Json show;
    for (const auto& e : host.events)
        if (e.value("type", "") == "view.show") show = e;
    ASSERT_FALSE(show.is_null());
    EXPECT_EQ(show["scalars"]["model_id"], id);
    EXPECT_EQ(show["scalars"]["values"].size(), static_cast<size_t>(scene->after.V.rows()));
    EXPECT_EQ(show["scalars"]["diverging"], true);
    EXPECT_EQ(show["scalars"]["range"].size(), 2u);
    EXPECT_EQ(logic.call("state", {})["step"], 4);
    EXPECT_EQ(logic.call("result", {})["result_model_id"], id);
    EXPECT_EQ(host.badEvents_, 0);
}

TEST_F(CompareModuleLogic, MirrorSuggestsTheDeficitForFatGrafting) {
    std::vector<Vec3> right;
    for (const Vec3& m : scene->markers) right.push_back(Vec3(-m.x(), m.y(), m.z()));
    const std::string grafted = host.add("grafted", TriMesh{scene->after.V * kDmPerMm, scene->after.F});
    logic.call("select", {{"a", grafted}});
    logic.call("markers.set", {{"positions", pointsDm(right)}});
    EXPECT_THROW(logic.call("compare.start", {}), UserError);  // neither B nor mirror
    logic.call("params.set", {{"mirror", true}});
    logic.call("compare.start", {});
    const Json suggested = host.waitFor("volume.suggested", 60);
    ASSERT_FALSE(suggested.is_null());
    EXPECT_EQ(suggested["for_module"], "fat-grafting");
    EXPECT_NEAR(suggested["volume_cm3"].get<double>() * 1000.0, scene->volume, 0.05 * scene->volume);
    ASSERT_TRUE(host.waitIdle(logic));
}

TEST_F(CompareModuleLogic, CancelReturnsAtOnceAndKeepsNothing) {
    logic.call("select", {{"a", a}, {"b", b}});
    const auto models = host.modelCount();
    logic.call("compare.start", {});
    logic.call("compare.cancel", {});
    ASSERT_TRUE(host.waitIdle(logic));
    // Either the cancel arrived in time, or the job had already finished: never both, never neither.
    EXPECT_EQ(host.count("cancelled") + host.count("completed"), 1u);
    if (host.count("cancelled")) {
        EXPECT_EQ(host.modelCount(), models);
    }
    EXPECT_THROW(logic.call("compare.cancel", {}), UserError);  // nothing runs
}

// A job whose code throws something that is not a std::exception (the host's postEvent, on the
// worker, throws an int) ends with an error, and the module takes the next command (issue 16).
TEST_F(CompareModuleLogic, ANonStdThrowInTheJobEndsItWithAnErrorAndTheNextJobRuns) {
    logic.call("select", {{"a", a}, {"b", b}});
    host.beforePost = [this](const Json& e) {
        if (!host.onMainThread() && e.value("type", "") == "progress") throw 42;
    };
    logic.call("compare.start", {});
    ASSERT_TRUE(host.waitIdle(logic, 60)) << "still busy after a non-std throw";
    const Json err = host.waitFor("error", 5);
    ASSERT_TRUE(err.is_object());
    EXPECT_NE(err.dump().find("internal error in the comparison"), std::string::npos) << err.dump();
    host.beforePost = nullptr;
    logic.call("compare.start", {});
    ASSERT_FALSE(host.waitFor("completed", 60).is_null());
    ASSERT_TRUE(host.waitIdle(logic));
}

TEST_F(CompareModuleLogic, ReadableRefusals) {
    EXPECT_THROW(logic.call("select", {{"a", "nope"}}), UserError);
    EXPECT_THROW(logic.call("select", {{"a", a}, {"b", a}}), UserError);
    logic.call("select", {{"a", a}, {"b", b}});
    EXPECT_THROW(logic.call("params.set", {{"keep_fraction", 2}}), UserError);
    EXPECT_THROW(logic.call("params.set", {{"align", "magic"}}), UserError);
    EXPECT_THROW(logic.call("landmarks.set", {{"model", "c"}, {"positions", Json::array()}}), UserError);
    EXPECT_THROW(logic.call("no.such", {}), UserError);
    EXPECT_THROW(logic.call("result", {}), UserError);
    // Markers far off the surface: the job reports an error event naming the problem.
    logic.call("markers.set", {{"positions", {{5, 5, 5}, {5, 6, 5}, {6, 5, 5}}}});
    logic.call("compare.start", {});
    const Json error = host.waitFor("error", 60);
    ASSERT_FALSE(error.is_null());
    EXPECT_NE(error["message"].get<std::string>().find("marker"), std::string::npos) << error.dump();
    EXPECT_FALSE(error.contains("exit_code"));  // a refusal, not an internal error
    ASSERT_TRUE(host.waitIdle(logic));
}

TEST_F(CompareModuleLogic, SessionRoundTrip) {
    logic.call("select", {{"a", a}, {"b", b}});
    logic.call("markers.set", {{"positions", pointsDm(scene->markers)}});
    logic.call("params.set", {{"keep_fraction", 0.8}, {"align", "none"}});
    const Json saved = logic.call("session.save", {});
    CompareLogic other(host);
    other.call("session.load", saved);
    EXPECT_EQ(other.call("session.save", {}), saved);
    Json bad = saved;
    bad["parameters"]["keep_fraction"] = 7;
    EXPECT_THROW(other.call("session.load", bad), UserError);
    bad = saved;
    bad["version"] = 2;
    EXPECT_THROW(other.call("session.load", bad), UserError);
}

// A reopened session shows the same result: the map (view.show with the same values), the
// numbers, step 4, and an export byte for byte the first one's; nothing is computed again.
TEST_F(CompareModuleLogic, AReopenedSessionRestoresTheResultAndItsMap) {
    namespace fs = std::filesystem;
    logic.call("select", {{"a", a}, {"b", b}});
    logic.call("markers.load", {{"path", planner::test::sourceDir() + "/resources/models/phantom-left-cheek.mrk.json"}});
    logic.call("compare.start", {});
    ASSERT_FALSE(host.waitFor("completed", 60).is_null());
    ASSERT_TRUE(host.waitIdle(logic));
    const Json saved = logic.call("session.save", {});
    EXPECT_TRUE(saved["input_files"].contains("markers"));
    ASSERT_TRUE(saved["result"].is_object());
    const std::string resultId = saved["result"]["model_id"];
    const fs::path dir = fs::path(PLANNER_BINARY_DIR) / "compare-session-restore";
    fs::remove_all(dir);
    logic.call("export", {{"out", (dir / "first").string()}});

    host.events.clear();
    CompareLogic reopened(host);
    reopened.call("session.load", saved);
    const Json state = reopened.call("state", {});
    EXPECT_EQ(state["step"], 4);
    EXPECT_EQ(state["result_model_id"], resultId);
    EXPECT_EQ(state["report"], logic.call("state", {})["report"]);
    EXPECT_FALSE(reopened.busy());  // nothing runs: the result is the saved one
    Json show, restored;
    host.pump(0.1);
    for (const auto& e : host.events) {
        if (e.value("type", "") == "view.show") show = e;
        if (e.value("type", "") == "session.restored") restored = e;
    }
    ASSERT_TRUE(restored.is_object());
    EXPECT_EQ(restored["restored"], true);
    ASSERT_TRUE(show.is_object()) << "the reopened session does not show the map";
    EXPECT_EQ(show["scalars"]["model_id"], resultId);
    EXPECT_EQ(show["scalars"]["values"], saved["result"]["distance_mm"]);
    EXPECT_EQ(show["scalars"]["range"], saved["result"]["report"]["distance"]["colour_range_mm"]);
    EXPECT_EQ(reopened.call("session.save", {}), saved);
    reopened.call("export", {{"out", (dir / "again").string()}});
    for (const char* f : {"compared.ply", "distances.csv", "map.png", "report.json"}) {
        std::ifstream x(dir / "first" / f, std::ios::binary), y(dir / "again" / f, std::ios::binary);
        const std::string bx((std::istreambuf_iterator<char>(x)), {}), by((std::istreambuf_iterator<char>(y)), {});
        EXPECT_FALSE(bx.empty());
        EXPECT_TRUE(bx == by) << f << " differs after the session was reopened";
    }
    fs::remove_all(dir);

    // The result model deleted, or its distances not fitting it: the rest loads, the result does
    // not, and the event says why.
    Json broken = saved;
    broken["result"]["distance_mm"].erase(0);
    host.events.clear();
    CompareLogic other(host);
    other.call("session.load", broken);
    EXPECT_EQ(other.call("state", {})["step"], 2);
    EXPECT_TRUE(other.call("state", {})["report"].is_null());
    EXPECT_EQ(other.call("state", {})["outline"].size(), scene->markers.size());
    host.pump(0.1);
    Json refused;
    for (const auto& e : host.events)
        if (e.value("type", "") == "session.restored") refused = e;
    ASSERT_TRUE(refused.is_object());
    EXPECT_EQ(refused["restored"], false);
    EXPECT_NE(refused["message"].get<std::string>().find("distances"), std::string::npos) << refused.dump();
    host.remove(resultId);
    CompareLogic third(host);
    third.call("session.load", saved);
    EXPECT_TRUE(third.call("state", {})["report"].is_null());
    EXPECT_NE(third.call("state", {})["error"].get<std::string>().find("not in the session"), std::string::npos);
}

TEST_F(CompareModuleLogic, ExportWritesThePlyCsvReportAndManifest) {
    namespace fs = std::filesystem;
    logic.call("select", {{"a", a}, {"b", b}});
    logic.call("compare.start", {});
    ASSERT_FALSE(host.waitFor("completed", 60).is_null());
    ASSERT_TRUE(host.waitIdle(logic));
    const fs::path dir = fs::path(PLANNER_BINARY_DIR) / "compare-logic-export";
    fs::remove_all(dir);
    // What an export killed half-way left behind (main's writer: no marker, some files).
    std::string pattern = dir.string() + ".tmp-XXXXXX";
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    const fs::path stale(pattern);
    std::ofstream(stale / "compared.ply") << "ply half";
    fs::last_write_time(stale, fs::file_time_type::clock::now() - std::chrono::hours(2));
    const Json written = logic.call("export", {{"out", dir.string()}});
    EXPECT_FALSE(fs::exists(stale)) << "the killed run's temporary was not swept";
    EXPECT_EQ(written["files"].size(), 5u);
    EXPECT_FALSE(written.contains("exit_code"));
    for (const char* f : {"compared.ply", "distances.csv", "report.json", "map.png", "export-manifest.json"})
        EXPECT_TRUE(fs::exists(dir / f)) << f;
    std::ifstream ply(dir / "compared.ply");
    std::string header, line;
    while (std::getline(ply, line) && line != "end_header") header += line + "\n";
    EXPECT_NE(header.find("property float quality"), std::string::npos);
    EXPECT_NE(header.find("comment unit mm"), std::string::npos);
    std::ifstream csv(dir / "distances.csv");
    std::getline(csv, line);
    EXPECT_EQ(line, "vertex,x,y,z,distance_mm,covered,inside_outline");
    // Again into the same folder: replaced. A folder with a file of the user's: refused, unless force.
    EXPECT_NO_THROW(logic.call("export", {{"out", dir.string()}}));
    std::ofstream(dir / "consent.pdf") << "x";
    EXPECT_THROW(logic.call("export", {{"out", dir.string()}}), UserError);
    EXPECT_NO_THROW(logic.call("export", {{"out", dir.string()}, {"force", true}}));
    EXPECT_TRUE(fs::exists(dir / "consent.pdf"));
    for (const auto& e : fs::directory_iterator(dir.parent_path()))
        EXPECT_EQ(e.path().filename().string().rfind("compare-logic-export.tmp-", 0), std::string::npos) << e.path();
    EXPECT_THROW(logic.call("export.check", {{"out", (dir / "consent.pdf").string()}}), UserError);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace planner::compare

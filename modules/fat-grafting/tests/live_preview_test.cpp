// The live preview: frames on the worker while the slider moves, stale requests dropped, the
// warm start landing where the exact solve does, and the exact solve taking the worker over.
#include <gtest/gtest.h>

#include <algorithm>

#include "fake_host.h"
#include "logic/fat_grafting_logic.h"
#include "logic/injection_setup.h"
#include "logic/live_preview.h"
#include "planner/physics/injection.h"
#include "test_scenes.h"

using namespace planner;
using namespace planner::fat_grafting;
using namespace planner::fat_grafting::test;

namespace {

struct Preview : ::testing::Test {
    FakeHost host;
    std::unique_ptr<FatGraftingLogic> logic = std::make_unique<FatGraftingLogic>(host);
    std::string modelId;

    void SetUp() override {
        modelId = host.add("sphere", sphereDm(3), {{"source", {{"unit", "dm"}, {"scale", 1.0}}}});
        call("select_model", {{"model_id", modelId}});
        for (const auto& p : capRing(25.0)) call("markers.add", {{"position", positionJson(p)}});
        call("params.set", {{"target_edge_mm", 6.0}, {"gravity", false}});
        call("region.confirm");
        ASSERT_TRUE(host.waitFor("region.ready").is_object());
    }
    Json call(const std::string& method, const Json& args = Json::object()) { return logic->call(method, args); }

    std::vector<Json> eventsOf(const std::string& type, std::size_t from = 0) {
        std::vector<Json> out;
        for (std::size_t i = from; i < host.events.size(); ++i)
            if (host.events[i].value("type", "") == type) out.push_back(host.events[i]);
        return out;
    }
    // The preview event of `volume`, waited for.
    Json waitForPreviewOf(double volume, std::size_t from) {
        for (int i = 0; i < 600; ++i) {
            for (const Json& e : eventsOf("preview", from))
                if (e["preview"].is_object() && e["preview"]["volume_cm3"].get<double>() == volume) return e["preview"];
            host.pump(0.05);
        }
        return nullptr;
    }
};

}  // namespace

TEST_F(Preview, FramesFollowTheSliderAndStaleRequestsAreDropped) {
    const std::size_t from = host.events.size();
    EXPECT_TRUE(call("preview.volume", {{"volume_cm3", 2.0}}).value("started", false));
    // Moved on before the first frame is back: only the newest waits.
    for (double v : {3.0, 4.0, 5.0}) EXPECT_TRUE(call("preview.volume", {{"volume_cm3", v}}).value("queued", false));
    const Json last = waitForPreviewOf(5.0, from);
    ASSERT_TRUE(last.is_object()) << "no preview frame at 5 cm³";
    const auto frames = eventsOf("view.preview", from);
    ASSERT_EQ(2u, frames.size()) << "3 and 4 cm³ were stale and should not have been solved";
    EXPECT_EQ(2.0, frames[0]["volume_cm3"].get<double>());
    const Json& shown = frames.back();
    EXPECT_EQ(5.0, shown["volume_cm3"].get<double>());
    EXPECT_EQ(modelId, shown["model_id"].get<std::string>());
    const Json& mesh = shown["mesh"];
    ASSERT_GT(mesh["triangles"].size(), 10u);
    EXPECT_EQ(mesh["vertices"].size(), shown["values"].size()) << "one displacement per patch vertex";
    double biggest = 0;
    for (const Json& v : shown["values"]) biggest = std::max(biggest, v.get<double>());
    EXPECT_NEAR(last["max_displacement_mm"].get<double>(), biggest, 1e-9) << "an injection pushes outward";
    EXPECT_EQ(State::Ready, logic->state()) << "a preview is no job: the steps stay free";

    // The exact solve at the same volume: the preview (a few warm Newton steps) shows the same bump.
    call("params.set", {{"volume_cm3", 5.0}});
    const std::size_t beforeRun = host.events.size();
    call("simulate.start");
    ASSERT_TRUE(host.waitIdle(*logic));
    host.pump(0.1);
    const Json report = call("result")["report"];
    EXPECT_NEAR(report["max_displacement_mm"].get<double>(), last["max_displacement_mm"].get<double>(),
                0.02 * report["max_displacement_mm"].get<double>());
    // The preview went from the view before the result came.
    bool cleared = false;
    for (std::size_t i = beforeRun; i < host.events.size(); ++i) {
        const Json& e = host.events[i];
        if (e.value("type", "") == "view.preview" && e.value("clear", false)) cleared = true;
        if (e.value("type", "") == "view.show") {
            EXPECT_TRUE(cleared) << "the result was shown with the preview still drawn";
            break;
        }
    }
    EXPECT_TRUE(cleared);
}

TEST_F(Preview, TheExactSolveTakesTheWorkerFromARunningFrame) {
    call("preview.volume", {{"volume_cm3", 6.0}});
    call("preview.volume", {{"volume_cm3", 7.0}});  // waits
    call("params.set", {{"volume_cm3", 4.0}});
    const std::size_t from = host.events.size();
    call("simulate.start");  // the running frame is cancelled, the waiting one dropped
    ASSERT_TRUE(host.waitIdle(*logic));
    host.pump(0.3);
    EXPECT_TRUE(call("result")["report"].value("converged", false));
    for (const Json& e : eventsOf("view.preview", from))
        EXPECT_TRUE(e.value("clear", false)) << "a preview frame was drawn over the exact result: " << e["volume_cm3"];
    EXPECT_TRUE(call("preview.end").value("ended", false));
}

TEST_F(Preview, RefusedWithoutARegionAndForAVolumeOutOfRange) {
    EXPECT_THROW(call("preview.volume", {{"volume_cm3", "a lot"}}), UserError);
    EXPECT_THROW(call("preview.volume", {{"volume_cm3", -1e9}}), UserError);  // more than the tissue holds
    call("discard");
    ASSERT_TRUE(host.waitIdle(*logic));
    EXPECT_THROW(call("preview.volume", {{"volume_cm3", 2.0}}), UserError);
}

// The solver's warm start: from a converged solution the equilibrium solve stays there.
TEST(WarmStart, FromTheSolutionTheSolverStaysAtIt) {
    FakeHost host;
    const TriMesh sphere = sphereDm(3);
    std::vector<Marker> markers;
    for (const auto& p : capRing(25.0)) markers.push_back(Marker{"", p});
    Parameters params;
    params.targetEdgeMm = 6.0;
    params.gravity = false;
    params.volumeCm3 = 5.0;
    const PreparedRegion prepared = prepareRegion("m", sphere, markers, params);
    const InjectionSetup setup = makeInjection(prepared, params);
    physics::SolveOptions o;
    const physics::SolveResult cold = physics::solveInjection(setup.problem, params.solver, o);
    ASSERT_EQ(physics::SolveStatus::Converged, cold.status);
    o.initialPositions = &cold.x;
    const physics::SolveResult warm = physics::solveInjection(setup.problem, params.solver, o);
    ASSERT_EQ(physics::SolveStatus::Converged, warm.status);
    EXPECT_LE(warm.iterations, 1);
    EXPECT_LT((warm.x - cold.x).cwiseAbs().maxCoeff(), 1e-7);
    // A wrong shape is ignored: the rest shape, the cold answer.
    const Vertices wrong = Vertices::Zero(3, 3);
    o.initialPositions = &wrong;
    const physics::SolveResult ignored = physics::solveInjection(setup.problem, params.solver, o);
    EXPECT_EQ(cold.iterations, ignored.iterations);
}

// The real module library, loaded by the host core as planner-cli and the GUI load it, driven
// through its commands with a main-thread queue this test pumps.
#include <gtest/gtest.h>

#include <chrono>
#include <random>
#include <thread>

#include "planner/geometry/volume.h"
#include "planner/host/blocking_queue.h"
#include "planner/host/model_store.h"
#include "planner/host/module_instance.h"
#include "planner/host/module_library.h"
#include "test_scenes.h"

using namespace planner;
using namespace planner::fat_grafting::test;

namespace {

struct Loaded : ::testing::Test {
    host::ModelStore store;
    host::BlockingMainThreadQueue queue;
    std::shared_ptr<host::ModuleLibrary> library;
    std::unique_ptr<host::ModuleInstance> module;
    std::vector<Json> events;
    std::string modelId;
    TriMesh input = sphereDm(3);

    void SetUp() override {
        std::string error;
        library = host::ModuleLibrary::open(FAT_GRAFTING_MODULE_PATH, error);
        ASSERT_TRUE(library) << error;
        module = std::make_unique<host::ModuleInstance>(library, store, queue);
        module->subscribe([this](const Json& e) { events.push_back(e); });
        modelId = store.add("sphere", input);
    }
    void TearDown() override {
        module.reset();
        queue.pump(0.0);
    }
    Json ok(const std::string& method, const Json& args = Json::object()) {
        const host::CallResult r = module->call(method, args);
        EXPECT_TRUE(r.ok) << method << ": " << r.value.dump();
        return r.value;
    }
    Json waitFor(const std::string& type, double seconds = 120) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        std::size_t seen = 0;
        while (std::chrono::steady_clock::now() < deadline) {
            for (; seen < events.size(); ++seen)
                if (events[seen].value("type", "") == type) return events[seen];
            queue.pump(0.02);
        }
        return nullptr;
    }
    std::string state() { return ok("state")["state"]; }
    void waitIdle() {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
        while (std::chrono::steady_clock::now() < deadline) {
            queue.pump(0.01);
            const std::string s = state();
            if (s == "NULL" || s == "READY") return;
        }
        ADD_FAILURE() << "never idle";
    }
    void prepare() {
        ok("select_model", {{"model_id", modelId}});
        for (const auto& p : capRing()) ok("markers.add", {{"position", positionJson(p)}});
        ok("params.set", {{"target_edge_mm", 6.0}, {"gravity", "off"}});
        ok("region.confirm");
        ASSERT_TRUE(waitFor("region.ready").is_object());
        events.clear();
    }
};

}  // namespace

TEST_F(Loaded, DescribesItselfAndItsCommands) {
    EXPECT_EQ(module->descriptor().id, "fat-grafting");
    const Json cmds = module->commands();
    ASSERT_TRUE(cmds.is_array());
    EXPECT_GT(cmds.size(), 15u);
    const host::CallResult bad = module->call("no.such", Json::object());
    EXPECT_FALSE(bad.ok);
    EXPECT_NE(bad.value.value("error", "").find("unknown command"), std::string::npos);
}

TEST_F(Loaded, EveryStepThroughTheAbi) {
    EXPECT_EQ(state(), "NULL");
    prepare();
    EXPECT_EQ(state(), "READY");
    ok("params.set", {{"volume_cm3", 10}});
    ok("simulate.start");
    const Json done = waitFor("completed");
    ASSERT_TRUE(done.is_object());
    waitIdle();
    EXPECT_EQ(state(), "READY");
    EXPECT_EQ(store.ids().size(), 2u);
    const host::StoredModel* result = store.find(done["result_model_id"]);
    ASSERT_NE(result, nullptr);
    EXPECT_NEAR(1000 * (geometry::signedVolume(result->mesh) - geometry::signedVolume(input)), 10.0, 0.01);
    EXPECT_EQ(store.find(modelId)->mesh.V, input.V);
    EXPECT_TRUE(result->metadata["fat_grafting"].contains("volume_after_cm3"));
    const Json st = ok("state");
    EXPECT_EQ(st["step"], 4);
    // A bad command argument is a readable error through the ABI too.
    const host::CallResult bad = module->call("params.set", {{"volume_cm3", "lots"}});
    EXPECT_FALSE(bad.ok);
    EXPECT_NE(bad.value.value("error", "").find("volume_cm3"), std::string::npos);
}

TEST_F(Loaded, CancelAndDiscardAtRandomMoments) {
    prepare();
    std::mt19937 rng(11);
    std::size_t expectedModels = 1;
    for (int round = 0; round < 10; ++round) {
        ok("params.set", {{"volume_cm3", 6}});
        ok("simulate.start");
        std::this_thread::sleep_for(std::chrono::microseconds(rng() % 15000));
        if (rng() % 3 == 0) queue.pump(0.0);  // let some events (maybe the end) through first
        const bool completedBefore = store.ids().size() > expectedModels;  // saved before the cancel
        const bool discard = round % 2 == 1;
        const Json reply = ok(discard ? "discard" : "simulate.cancel");
        waitIdle();
        // A cancel wins unless the result was already saved before it.
        if (completedBefore) expectedModels = store.ids().size();
        EXPECT_EQ(reply["cancelling"].get<bool>(), !completedBefore) << reply.dump();
        EXPECT_EQ(state(), discard ? "NULL" : "READY");
        EXPECT_EQ(store.ids().size(), expectedModels);
        EXPECT_EQ(store.find(modelId)->mesh.V, input.V);
        events.clear();
        if (discard) {
            ok("region.confirm");
            ASSERT_TRUE(waitFor("region.ready").is_object());
            events.clear();
        }
    }
}

TEST_F(Loaded, UnloadingDuringProcessJoinsTheWorker) {
    prepare();
    ok("simulate.start");
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    module.reset();  // ModuleInstance destroys the module: cancel + join, no crash
    queue.pump(0.05);
    EXPECT_EQ(store.ids().size(), 1u);
}

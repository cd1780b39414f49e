// The host services as a module sees them: commands, events from a worker thread delivered on
// the main thread, the model store, and the script runner driving it all.
#include <gtest/gtest.h>

#include <thread>

#include "one_triangle.h"
#include "planner/host/blocking_queue.h"
#include "planner/host/module_instance.h"
#include "planner/host/script_runner.h"
#include "one_triangle.h"

using namespace planner::host;
using planner::Json;

namespace {

std::shared_ptr<ModuleLibrary> echoLibrary() {
    std::string error;
    auto library = ModuleLibrary::open(std::string(PLANNER_FIXTURE_MODULE_DIR) + "/libecho.so", error);
    EXPECT_TRUE(library) << error;
    return library;
}

}  // namespace

TEST(ModuleInstance, CommandsReplyAndFailuresCarryMessages) {
    ModelStore store;
    BlockingMainThreadQueue queue;
    ModuleInstance module(echoLibrary(), store, queue);
    const CallResult echoed = module.call("echo", Json{{"x", 1.5}});
    ASSERT_TRUE(echoed.ok);
    EXPECT_EQ(echoed.value, (Json{{"x", 1.5}}));
    const CallResult failed = module.call("fail", Json::object());
    EXPECT_FALSE(failed.ok);
    EXPECT_EQ(failed.value.value("error", ""), "this command always fails");
}

TEST(ModuleInstance, EventsFromAWorkerArriveOnTheMainThread) {
    ModelStore store;
    BlockingMainThreadQueue queue;
    ModuleInstance module(echoLibrary(), store, queue);
    const auto mainThread = std::this_thread::get_id();
    std::vector<Json> events;
    module.subscribe([&](const Json& e) {
        EXPECT_EQ(std::this_thread::get_id(), mainThread);
        events.push_back(e);
    });
    ASSERT_TRUE(module.call("ping.later", Json{{"n", 7}}).ok);
    for (int i = 0; i < 100 && events.empty(); ++i) queue.pump(0.1);
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0]["type"], "pong");
    EXPECT_EQ(events[0]["args"]["n"], 7);
}

TEST(ModuleInstance, TheModuleSeesTheModelStore) {
    ModelStore store;
    BlockingMainThreadQueue queue;
    ModuleInstance module(echoLibrary(), store, queue);
    EXPECT_EQ(module.call("models.count", Json::object()).value["count"], 0);
    store.add("tri", planner::test::oneTriangle());
    EXPECT_EQ(module.call("models.count", Json::object()).value["count"], 1);
}

TEST(ModuleInstance, EventsPostedAfterDestructionAreDropped) {
    ModelStore store;
    BlockingMainThreadQueue queue;
    int delivered = 0;
    {
        ModuleInstance module(echoLibrary(), store, queue);
        module.subscribe([&](const Json&) { ++delivered; });
        ASSERT_TRUE(module.call("ping.later", Json::object()).ok);
    }  // destroyed (worker joined) before the queued event is pumped
    queue.pump(0.2);
    EXPECT_EQ(delivered, 0);
}

TEST(ScriptRunner, RunsCallsWaitsForEventsAndSubstitutes) {
    ModelStore store;
    BlockingMainThreadQueue queue;
    ModuleInstance module(echoLibrary(), store, queue);
    ScriptRunner runner(module, store, [&](double s) { queue.pump(s); });
    const Json steps = Json::parse(R"([
        {"call": "echo", "args": {"value": 3}, "as": "first"},
        {"call": "ping.later", "args": {"from": "${first.value}"}},
        {"wait_for": "pong", "timeout_s": 30, "as": "pong"},
        {"call": "echo", "args": {"got": "${pong.args}"}, "print": true},
        {"call": "fail", "expect_error": true}
    ])");
    const ScriptOutcome outcome = runner.run(steps);
    ASSERT_TRUE(outcome.ok) << outcome.message;
    ASSERT_EQ(outcome.printed.size(), 1u);
    EXPECT_EQ(outcome.printed[0]["got"]["from"], 3);
}

TEST(ScriptRunner, AFailedCallStopsTheScriptWithItsMessage) {
    ModelStore store;
    BlockingMainThreadQueue queue;
    ModuleInstance module(echoLibrary(), store, queue);
    ScriptRunner runner(module, store, [&](double s) { queue.pump(s); });
    const ScriptOutcome outcome = runner.run(Json::parse(R"([{"call": "fail"}, {"call": "echo"}])"));
    EXPECT_FALSE(outcome.ok);
    EXPECT_EQ(outcome.message, "fail: this command always fails");
}

TEST(ScriptRunner, AWaitTimesOutWithAMessage) {
    ModelStore store;
    BlockingMainThreadQueue queue;
    ModuleInstance module(echoLibrary(), store, queue);
    ScriptRunner runner(module, store, [&](double s) { queue.pump(s); });
    const ScriptOutcome outcome = runner.run(Json::parse(R"([{"wait_for": "never", "timeout_s": 0.2}])"));
    EXPECT_FALSE(outcome.ok);
    EXPECT_NE(outcome.message.find("no 'never' event"), std::string::npos);
}

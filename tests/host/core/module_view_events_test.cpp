// What the real modules post reads through the host's one parser: every view.* and state event
// of fat grafting (pick, overlay with its region, a preview frame, the result) and of compare
// (pick, outline, the coloured result) on the bump scene. A module whose event the view would
// refuse fails here, not as a blank view in a screenshot test.
#include <gtest/gtest.h>

#include <chrono>
#include <set>

#include "bump_scene.h"
#include "planner/host/blocking_queue.h"
#include "planner/host/module_instance.h"
#include "planner/host/view_event_parse.h"

using namespace planner::host;
using planner::Json;

namespace {

std::shared_ptr<ModuleLibrary> viewEventsModule(const std::string& id) {
    std::string error;
    auto library = ModuleLibrary::open(std::string(PLANNER_MODULE_DIR) + "/lib" + id + ".so", error);
    EXPECT_TRUE(library) << error;
    return library;
}

// Every event a module posts, checked as it comes: view.* and state must parse.
struct ParsedEvents {
    std::vector<Json> all;
    std::set<std::string> viewTypes;  // the view.* types seen, all parsed
    int states = 0;
    void operator()(const Json& e) {
        all.push_back(e);
        std::string error;
        if (isViewEvent(e)) {
            ViewEvent parsed;
            EXPECT_TRUE(parseViewEvent(e, parsed, error)) << error;
            viewTypes.insert(e["type"].get<std::string>());
        } else if (e.value("type", "") == "state") {
            planner::sdk::ModuleState s;
            EXPECT_TRUE(parseModuleState(e, s, error)) << error << "\n" << e.dump().substr(0, 300);
            EXPECT_TRUE(s.fields.contains("step")) << "a state event is the whole state";
            ++states;
        }
    }
    bool saw(const std::string& type) const {
        for (const Json& e : all)
            if (e.value("type", "") == type) return true;
        return false;
    }
};

Json okCall(ModuleInstance& m, const std::string& method, const Json& args = Json::object()) {
    const CallResult r = m.call(method, args);
    EXPECT_TRUE(r.ok) << method << ": " << r.value.dump();
    return r.value;
}

void pumpUntil(BlockingMainThreadQueue& queue, const ParsedEvents& events, const std::string& type, int seconds = 120) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
    while (!events.saw(type) && std::chrono::steady_clock::now() < deadline) queue.pump(0.05);
    EXPECT_TRUE(events.saw(type)) << "no " << type << " within " << seconds << " s";
}

Json markersDm(const std::vector<planner::Vec3>& mm) {
    Json out = Json::array();
    for (const auto& m : mm) out.push_back({m.x() * 0.01, m.y() * 0.01, m.z() * 0.01});
    return out;
}

}  // namespace

TEST(ModuleViewEvents, FatGraftingsEventsAllParse) {
    const planner::test::BumpScene scene = planner::test::makeBumpScene();
    ModelStore store;
    BlockingMainThreadQueue queue;
    const std::string face = store.add("face", planner::TriMesh{scene.before.V * 0.01, scene.before.F});
    ModuleInstance fat(viewEventsModule("fat-grafting"), store, queue);
    ParsedEvents events;
    fat.subscribe([&](const Json& e) { events(e); });
    okCall(fat, "select_model", {{"model_id", face}});
    for (const Json& p : markersDm(scene.markers)) okCall(fat, "markers.add", {{"position", p}});
    okCall(fat, "region.confirm");
    pumpUntil(queue, events, "region.ready");
    okCall(fat, "preview.volume", {{"volume_cm3", 0.5}});
    pumpUntil(queue, events, "view.preview");
    okCall(fat, "params.set", {{"volume_cm3", 0.5}});
    okCall(fat, "simulate.start");
    pumpUntil(queue, events, "completed");
    queue.pump(0.0);
    for (const char* type : {"view.pick", "view.overlay", "view.preview", "view.show"})
        EXPECT_TRUE(events.viewTypes.count(type)) << "fat grafting posted no " << type;
    EXPECT_GT(events.states, 0);
}

TEST(ModuleViewEvents, ComparesEventsAllParse) {
    const planner::test::BumpScene scene = planner::test::makeBumpScene();
    ModelStore store;
    BlockingMainThreadQueue queue;
    const std::string before = store.add("before", planner::TriMesh{scene.before.V * 0.01, scene.before.F});
    const std::string after = store.add("after", planner::TriMesh{scene.after.V * 0.01, scene.after.F});
    ModuleInstance compare(viewEventsModule("compare"), store, queue);
    ParsedEvents events;
    compare.subscribe([&](const Json& e) { events(e); });
    okCall(compare, "select", {{"a", after}, {"b", before}});
    okCall(compare, "markers.set", {{"positions", markersDm(scene.markers)}});
    okCall(compare, "compare.start");
    pumpUntil(queue, events, "completed");
    queue.pump(0.0);
    for (const char* type : {"view.overlay", "view.show"})
        EXPECT_TRUE(events.viewTypes.count(type)) << "compare posted no " << type;
    EXPECT_GT(events.states, 0);
}

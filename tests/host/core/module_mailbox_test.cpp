// Compare's mirror suggests the graft volume to fat grafting through the host (issue 13 item 4):
// both real module libraries loaded into the host core, no module linking the other. The event
// compare posts ("for_module": "fat-grafting") reaches fat grafting's "host.event" command, its
// state offers the volume, and "volume.use_suggested" makes it the volume to inject.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>

#include "bump_scene.h"
#include "planner/host/blocking_queue.h"
#include "planner/host/module_instance.h"
#include "planner/host/module_mailbox.h"

using namespace planner::host;
using planner::Json;

namespace {

std::shared_ptr<ModuleLibrary> moduleLibrary(const std::string& id) {
    std::string error;
    auto library = ModuleLibrary::open(std::string(PLANNER_MODULE_DIR) + "/lib" + id + ".so", error);
    EXPECT_TRUE(library) << error;
    return library;
}

Json call(ModuleInstance& m, const std::string& method, const Json& args = Json::object()) {
    const CallResult r = m.call(method, args);
    EXPECT_TRUE(r.ok) << method << ": " << r.value.dump();
    return r.value;
}

// A face with a graft on its left cheek; compare's mirror outlines the right one (the graft's
// mirror image) and measures the deficit there: the graft's volume.
struct MirrorScene {
    planner::test::BumpScene scene = planner::test::makeBumpScene();
    Json rightOutlineDm() const {
        Json out = Json::array();
        for (const auto& m : scene.markers) out.push_back({-m.x() * 0.01, m.y() * 0.01, m.z() * 0.01});
        return out;
    }
};

// Runs compare's mirror on `faceId` and pumps until it posted its suggestion; returns it.
Json runMirror(ModuleInstance& compare, BlockingMainThreadQueue& queue, const std::string& faceId, const Json& outline) {
    Json suggested;
    const int token = compare.subscribe([&](const Json& e) {
        if (e.value("type", "") == "volume.suggested") suggested = e;
    });
    call(compare, "select", {{"a", faceId}});
    call(compare, "markers.set", {{"positions", outline}});
    call(compare, "params.set", {{"mirror", true}});
    call(compare, "compare.start");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (suggested.is_null() && std::chrono::steady_clock::now() < deadline) queue.pump(0.05);
    compare.unsubscribe(token);
    return suggested;
}

}  // namespace

TEST(ModuleMailbox, CompareSuggestsTheVolumeToFatGraftingLiveOrLater) {
    const MirrorScene s;
    ModelStore store;
    BlockingMainThreadQueue queue;
    const std::string face = store.add("grafted face", planner::TriMesh{s.scene.after.V * 0.01, s.scene.after.F});
    ModuleMailbox mailbox;
    ModuleInstance compare(moduleLibrary("compare"), store, queue);
    auto fat = std::make_unique<ModuleInstance>(moduleLibrary("fat-grafting"), store, queue);
    mailbox.attach(compare);
    mailbox.attach(*fat);
    EXPECT_TRUE(call(*fat, "state")["suggested_volume"].is_null());
    std::vector<Json> fatEvents;
    fat->subscribe([&](const Json& e) { fatEvents.push_back(e); });

    // Both live: the suggestion arrives as compare posts it.
    const Json sent = runMirror(compare, queue, face, s.rightOutlineDm());
    ASSERT_FALSE(sent.is_null()) << "compare's mirror posted no volume.suggested";
    const double deficit = sent["volume_cm3"].get<double>();
    EXPECT_NEAR(deficit * 1000.0, s.scene.volume, 0.05 * s.scene.volume);
    queue.pump(0.0);
    const Json offered = call(*fat, "state")["suggested_volume"];
    ASSERT_TRUE(offered.is_object()) << call(*fat, "state").dump();
    EXPECT_DOUBLE_EQ(offered["volume_cm3"].get<double>(), deficit);
    EXPECT_EQ(offered["from_module"], "compare");
    EXPECT_EQ(offered["model_id"], face);
    // Its panel hears of it (the panel shows "suggested by compare: X cm³" from this event or the state).
    queue.pump(0.0);
    EXPECT_TRUE(std::any_of(fatEvents.begin(), fatEvents.end(), [](const Json& e) { return e.value("type", "") == "volume.suggested"; }));
    const Json used = call(*fat, "volume.use_suggested");
    EXPECT_DOUBLE_EQ(used["parameters"]["volume_cm3"].get<double>(), deficit);

    // The desktop runs one module at a time: a fat-grafting instance made after the suggestion
    // receives it when attached.
    mailbox.detach(*fat);
    fat.reset();
    ModuleInstance later(moduleLibrary("fat-grafting"), store, queue);
    EXPECT_TRUE(call(later, "state")["suggested_volume"].is_null());
    mailbox.attach(later);
    EXPECT_DOUBLE_EQ(call(later, "state")["suggested_volume"]["volume_cm3"].get<double>(), deficit);
    mailbox.detach(later);
    mailbox.detach(compare);

    // A saved session keeps what is kept (session_file.h's "mailbox"); a reopened one hands it to
    // the fat-grafting instance attached after it.
    const Json saved = mailbox.keptAll();
    ModuleMailbox reopened;
    reopened.restore(saved);
    ModuleInstance afterReopen(moduleLibrary("fat-grafting"), store, queue);
    reopened.attach(afterReopen);
    EXPECT_DOUBLE_EQ(call(afterReopen, "state")["suggested_volume"]["volume_cm3"].get<double>(), deficit);
    EXPECT_EQ(reopened.keptAll(), saved);
    reopened.detach(afterReopen);
}

TEST(ModuleMailbox, OnlyAddressedEventsAreKeptAndTheSenderIsStampedByTheHost) {
    ModuleMailbox mailbox;
    mailbox.post(Json{{"type", "progress"}}, "compare");
    mailbox.post(Json{{"type", "volume.suggested"}, {"for_module", "compare"}}, "compare");  // to itself
    mailbox.post(Json{{"type", "volume.suggested"}, {"for_module", "fat-grafting"}, {"from_module", "forged"}, {"volume_cm3", 1.0}}, "compare");
    mailbox.post(Json{{"type", "volume.suggested"}, {"for_module", "fat-grafting"}, {"volume_cm3", 2.0}}, "compare");
    EXPECT_TRUE(mailbox.kept("compare").empty());
    const auto kept = mailbox.kept("fat-grafting");
    ASSERT_EQ(kept.size(), 1u);  // the latest of its type
    EXPECT_EQ(kept[0]["volume_cm3"], 2.0);
    EXPECT_EQ(kept[0]["from_module"], "compare");
}

TEST(ModuleMailbox, RestoreKeepsOnlyEventsAddressedWhereTheyAreFiled) {
    ModuleMailbox mailbox;
    mailbox.post(Json{{"type", "volume.suggested"}, {"for_module", "fat-grafting"}, {"volume_cm3", 2.0}}, "compare");
    const Json good = mailbox.keptAll();
    ASSERT_EQ(good["fat-grafting"]["volume.suggested"]["volume_cm3"], 2.0);
    Json odd = good;
    odd["compare"]["volume.suggested"] = good["fat-grafting"]["volume.suggested"];  // filed under another addressee
    odd["fat-grafting"]["other"] = 3;
    mailbox.restore(odd);
    EXPECT_EQ(mailbox.keptAll(), good);
    mailbox.restore(Json());
    EXPECT_TRUE(mailbox.keptAll().empty());
}

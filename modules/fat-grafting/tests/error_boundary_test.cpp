// No library's exception text reaches the surgeon (issue 12): the module call's error boundary.
#include <gtest/gtest.h>

#include <new>

#include "fake_host.h"
#include "logic/fat_grafting_logic.h"
#include "planner/sdk/error_boundary.h"
#include "test_scenes.h"

using namespace planner;
using namespace planner::fat_grafting;
using planner::sdk::userMessageFor;

TEST(ErrorBoundary, OurErrorsAreMessagesAndLibraryErrorsAreInternal) {
    std::string logged;
    auto log = [&logged](const std::string& d) { logged = d; };
    EXPECT_EQ(userMessageFor(std::runtime_error("the marker is off the model"), "x", log), "the marker is off the model");
    EXPECT_TRUE(logged.empty());
    try {
        (void)Json::parse("{").size();
    } catch (const std::exception& e) {
        const std::string message = userMessageFor(e, "markers.load", log);
        EXPECT_EQ(message.find("json.exception"), std::string::npos) << message;
        EXPECT_NE(message.find("internal error in markers.load"), std::string::npos) << message;
        EXPECT_NE(logged.find("json.exception"), std::string::npos) << logged;  // the detail is logged
    }
    const std::string memory = userMessageFor(std::bad_alloc(), "the region", log);
    EXPECT_NE(memory.find("internal error in the region: out of memory"), std::string::npos) << memory;
}

// A wrongly typed argument used to come back as "[json.exception.type_error.302] type must be string".
TEST(ErrorBoundary, AModuleCallNeverShowsAJsonLibraryMessage) {
    fat_grafting::test::FakeHost host;
    FatGraftingLogic logic(host);
    const std::string id = host.add("sphere", fat_grafting::test::sphereDm(2));
    logic.call("select_model", {{"model_id", id}});
    try {
        logic.call("markers.add", {{"position", {0.0, 0.0, 1.0}}, {"label", 5}});
        FAIL() << "a numeric label was accepted";
    } catch (const UserError& e) {
        EXPECT_EQ(std::string(e.what()).find("json.exception"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("internal error in fat-grafting markers.add"), std::string::npos) << e.what();
    }
}

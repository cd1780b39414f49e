// The SDK's side of the C ABI: whatever a module's C++ throws (also what is no std::exception)
// comes back as a failed reply or a log line, never as an exception unwinding into the host.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "planner/sdk/module.h"

using namespace planner;

namespace {

struct Recorder {
    std::vector<std::string> logs;
    bool mainThreadRequested = false;
    static void log(void* ctx, int, const char* message) { static_cast<Recorder*>(ctx)->logs.emplace_back(message); }
    static void postEvent(void*, const char*) {}
    static void requestMainThread(void* ctx) { static_cast<Recorder*>(ctx)->mainThreadRequested = true; }
    static const void* getInterface(void*, const char*) { return nullptr; }
};

struct Reply {
    int ok = -1;
    std::string json;
    static void capture(void* ctx, int ok, const char* json) {
        auto* r = static_cast<Reply*>(ctx);
        r->ok = ok;
        r->json = json ? json : "";
    }
};

// Throws what is no std::exception from every entry point.
class ThrowsAnything final : public sdk::Module {
public:
    using sdk::Module::Module;
    Json commands() const override { throw 42; }
    Json call(const std::string&, const Json&) override { throw std::string("not an exception class"); }
};

}  // namespace

TEST(SdkBoundary, NothingAModuleThrowsUnwindsIntoTheHost) {
    Recorder recorder;
    const PlannerHostV1 host{PLANNER_MODULE_ABI_VERSION, &recorder, &Recorder::log, &Recorder::postEvent,
                             &Recorder::requestMainThread, &Recorder::getInterface};
    ThrowsAnything module{sdk::Host(&host)};

    Reply list;
    EXPECT_NO_THROW(sdk::glue::listCommands(&module, &list, &Reply::capture));
    EXPECT_EQ(list.ok, 0);
    EXPECT_NE(list.json.find("error"), std::string::npos) << list.json;

    Reply call;
    EXPECT_NO_THROW(sdk::glue::callModule(&module, "anything", "{}", &call, &Reply::capture));
    EXPECT_EQ(call.ok, 0);
    EXPECT_NE(call.json.find("internal error in command"), std::string::npos) << call.json;

    module.runOnMainThread([] { throw 7; });
    EXPECT_TRUE(recorder.mainThreadRequested);
    EXPECT_NO_THROW(sdk::glue::onMainThread(&module));
    ASSERT_FALSE(recorder.logs.empty());
    EXPECT_NE(recorder.logs.back().find("a main-thread task failed"), std::string::npos) << recorder.logs.back();
}

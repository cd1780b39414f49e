// The ABI validator: every module built into the modules folder runs its whole lifecycle out
// of process and in process; every bad fixture is refused with a message a person can act on.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "planner/host/blocking_queue.h"
#include "planner/host/module_instance.h"
#include "planner/host/module_library.h"

using namespace planner::host;

namespace {

std::string fixture(const std::string& name) { return std::string(PLANNER_FIXTURE_MODULE_DIR) + "/libfixture-" + name + ".so"; }

}  // namespace

TEST(AbiValidator, EveryBuiltModulePassesItsLifecycle) {
    const auto libraries = findModuleLibraries({PLANNER_MODULE_DIR});
    // Not vacuous: the tree's own modules are among them.
    std::set<std::string> ids;
    for (const auto& path : libraries) ids.insert(probeOutOfProcess(path).descriptor.id);
    EXPECT_TRUE(ids.count("fat-grafting")) << "no fat-grafting module in " << PLANNER_MODULE_DIR;
    EXPECT_TRUE(ids.count("physics-scenarios")) << "no physics-scenarios module in " << PLANNER_MODULE_DIR;
    for (const auto& path : libraries) {
        SCOPED_TRACE(path);
        const ProbeResult probe = probeOutOfProcess(path);
        ASSERT_TRUE(probe.ok) << probe.message;
        EXPECT_EQ(probe.descriptor.abiVersion, PLANNER_MODULE_ABI_VERSION);
        EXPECT_FALSE(probe.descriptor.id.empty());

        std::string error;
        auto library = ModuleLibrary::open(path, error);
        ASSERT_TRUE(library) << error;
        ModelStore store;
        BlockingMainThreadQueue queue;
        for (int round = 0; round < 2; ++round) {  // create, list, destroy, create again
            ModuleInstance module(library, store, queue);
            const planner::Json commands = module.commands();
            ASSERT_TRUE(commands.is_array());
            EXPECT_FALSE(commands.empty()) << "a module offers at least one command";
            for (const auto& c : commands) EXPECT_TRUE(c.contains("name")) << c.dump();
            const CallResult unknown = module.call("no.such.command", planner::Json::object());
            EXPECT_FALSE(unknown.ok);
            EXPECT_TRUE(unknown.value.contains("error"));
            queue.pump(0.0);
        }
        EXPECT_TRUE(store.ids().empty()) << "creating and destroying a module leaves the store as it was";
    }
}

TEST(AbiValidator, TheEchoFixturePasses) {
    const ProbeResult probe = probeOutOfProcess(std::string(PLANNER_FIXTURE_MODULE_DIR) + "/libecho.so");
    EXPECT_TRUE(probe.ok) << probe.message;
    EXPECT_EQ(probe.descriptor.id, "echo");
    EXPECT_EQ(probe.descriptor.version, "1.0.0");
}

TEST(AbiValidator, WrongAbiVersionIsRefusedByVersion) {
    const ProbeResult probe = probeOutOfProcess(fixture("wrong_abi"));
    EXPECT_FALSE(probe.ok);
    EXPECT_NE(probe.message.find("ABI version 99"), std::string::npos) << probe.message;
    EXPECT_NE(probe.message.find("version 1"), std::string::npos) << probe.message;
}

TEST(AbiValidator, MissingEntrySymbolIsRefused) {
    const ProbeResult probe = probeOutOfProcess(fixture("missing_symbol"));
    EXPECT_FALSE(probe.ok);
    EXPECT_NE(probe.message.find("no 'planner_module_entry' entry symbol"), std::string::npos) << probe.message;
}

TEST(AbiValidator, ThrowingCreateIsRefusedWithItsMessage) {
    const ProbeResult probe = probeOutOfProcess(fixture("throwing_create"));
    EXPECT_FALSE(probe.ok);
    EXPECT_NE(probe.message.find("create"), std::string::npos) << probe.message;
    EXPECT_NE(probe.message.find("the fixture refuses to start"), std::string::npos) << probe.message;
}

TEST(AbiValidator, CrashingCreateIsRefusedAndTheHostSurvives) {
    const ProbeResult probe = probeOutOfProcess(fixture("crashing_create"));
    EXPECT_FALSE(probe.ok);
    EXPECT_NE(probe.message.find("crashed during 'create'"), std::string::npos) << probe.message;
    // Plainly a SIGSEGV; under AddressSanitizer its handler exits with a code instead.
    const bool signalled = probe.message.find("signal 11") != std::string::npos;
    const bool exited = probe.message.find("exit code") != std::string::npos;
    EXPECT_TRUE(signalled || exited) << probe.message;
}

TEST(AbiValidator, NotALibraryIsRefused) {
    const ProbeResult probe = probeOutOfProcess(std::string(PLANNER_SOURCE_DIR) + "/CMakeLists.txt");
    EXPECT_FALSE(probe.ok);
    EXPECT_NE(probe.message.find("cannot be loaded"), std::string::npos) << probe.message;
}

TEST(AbiValidator, DiscoveryListsGoodAndRefusedFixturesWithoutStopping) {
    const auto results = discoverModules({PLANNER_FIXTURE_MODULE_DIR});
    int ok = 0, refused = 0;
    for (const auto& r : results) (r.ok ? ok : refused)++;
    EXPECT_EQ(ok, 1);
    EXPECT_EQ(refused, 4);
}

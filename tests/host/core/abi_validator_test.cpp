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
std::string abiFixture(const std::string& name) { return std::string(PLANNER_ABI_FIXTURE_DIR) + "/libfixture-" + name + ".so"; }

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
    EXPECT_NE(probe.message.find("module ABI 99.0"), std::string::npos) << probe.message;
    EXPECT_NE(probe.message.find("loads modules of ABI 1.x only"), std::string::npos) << probe.message;
}

// ABI growth (issue 16): any minor of the host's major loads, another major is refused by name.
TEST(AbiValidator, AModuleOfAnotherMinorLoadsAndAnotherMajorIsRefused) {
    ASSERT_EQ(PLANNER_MODULE_ABI_MAJOR, 1u);
    ASSERT_GE(PLANNER_MODULE_ABI_MINOR, 1u) << "the 1.0 case below needs a host newer than 1.0";
    struct Case {
        const char* fixture;
        unsigned handed;  // what the module must receive in PlannerHostV1.abi_version
    };
    // Built against the 1.0 header, whose create wants exactly 1u: the host hands it 1.0.
    // Built for 1.7 (newer than this host): it gets the host's own 1.x and asks for interfaces by id.
    for (const Case c : {Case{"abi_1_0", 1u}, Case{"abi_1_7", PLANNER_MODULE_ABI_VERSION}}) {
        SCOPED_TRACE(c.fixture);
        const ProbeResult probe = probeOutOfProcess(abiFixture(c.fixture));
        ASSERT_TRUE(probe.ok) << probe.message;
        std::string error;
        auto library = ModuleLibrary::open(abiFixture(c.fixture), error);
        ASSERT_TRUE(library) << error;
        ModelStore store;
        BlockingMainThreadQueue queue;
        ModuleInstance module(library, store, queue);
        const CallResult handed = module.call("host_abi", planner::Json::object());
        ASSERT_TRUE(handed.ok) << handed.value.dump();
        EXPECT_EQ(handed.value["host_abi"], c.handed);
    }
    EXPECT_EQ(abiVersionText(1u), "1.0");
    EXPECT_EQ(abiVersionText(0x00070001u), "1.7");

    const ProbeResult next = probeOutOfProcess(abiFixture("abi_2_0"));
    EXPECT_FALSE(next.ok);
    EXPECT_NE(next.message.find("built for module ABI 2.0"), std::string::npos) << next.message;
    EXPECT_NE(next.message.find("rebuild the module against a 1.x SDK"), std::string::npos) << next.message;
    std::string error;
    EXPECT_FALSE(ModuleLibrary::open(abiFixture("abi_2_0"), error));
    EXPECT_NE(error.find("ABI 2.0"), std::string::npos) << error;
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

// The probe against hostile libraries: a forged verdict on stdout, a process left holding the
// pipes, a library that hangs, random ELF files; the probe cache; a crash in a module command
// named by the module.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "planner/host/blocking_queue.h"
#include "planner/host/module_instance.h"
#include "planner/host/module_library.h"
#include "temp_folder.h"

using namespace planner::host;
namespace fs = std::filesystem;

namespace {

using planner::test::TempFolder;

std::string hostile(const std::string& name) { return std::string(PLANNER_HOSTILE_MODULE_DIR) + "/libhostile-" + name + ".so"; }

// Sets an environment variable for one scope.
struct ScopedEnv {
    std::string name;
    std::string old;
    bool had;
    ScopedEnv(const std::string& n, const std::string& value) : name(n) {
        const char* o = std::getenv(n.c_str());
        had = o != nullptr;
        if (had) old = o;
        ::setenv(n.c_str(), value.c_str(), 1);
    }
    ~ScopedEnv() {
        if (had) ::setenv(name.c_str(), old.c_str(), 1);
        else ::unsetenv(name.c_str());
    }
};

// True while `pid` is a live (not zombie) process.
bool running(pid_t pid) {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string text;
    if (!std::getline(stat, text)) return false;
    const auto close = text.rfind(')');
    return close != std::string::npos && close + 2 < text.size() && text[close + 2] != 'Z' && text[close + 2] != 'X';
}

pid_t readPid(const std::string& file) {
    int pid = 0;
    std::ifstream(file) >> pid;
    return pid;
}

// An ELF file of this machine's class whose every other byte is random: glibc's dlopen calls
// it "No such file or directory".
void writeRandomElf(const std::string& path, unsigned seed) {
    std::mt19937 rng(seed);
    std::string bytes = std::string("\x7f" "ELF\x02\x01\x01", 7);
    for (int i = 0; i < 4000; ++i) bytes.push_back(static_cast<char>(rng()));
    std::ofstream(path, std::ios::binary) << bytes;
}

}  // namespace

TEST(ProbeHostile, AForgedResultLineOnStdoutIsNotAVerdict) {
    const ProbeResult probe = probeOutOfProcess(hostile("forged_result"));
    EXPECT_FALSE(probe.ok) << "the module printed its own verdict and was believed";
    EXPECT_NE(probe.descriptor.id, "forged");
    EXPECT_NE(probe.message.find("during 'create'"), std::string::npos) << probe.message;
    EXPECT_NE(probe.output.find("result {"), std::string::npos) << "its output is captured apart: " << probe.output;
}

TEST(ProbeHostile, AChildHoldingThePipesIsNotWaitedForAndDoesNotSurvive) {
    TempFolder dir("planner-probe-test");
    const std::string pidFile = (dir.path() / "pid").string();
    ScopedEnv env("PLANNER_FIXTURE_PID_FILE", pidFile);
    const ProbeResult probe = probeOutOfProcess(hostile("lingering_child"));
    // The probe finished its checks and said so; the module's extra process changes nothing.
    EXPECT_TRUE(probe.ok) << probe.message;
    EXPECT_FALSE(probe.timedOut) << probe.message;
    const pid_t child = readPid(pidFile);
    ASSERT_GT(child, 0);
    for (int i = 0; i < 100 && running(child); ++i) ::usleep(10000);  // SIGKILL is asynchronous
    EXPECT_FALSE(running(child)) << "the module's process " << child << " keeps running";
    if (running(child)) ::kill(child, SIGKILL);
}

TEST(ProbeHostile, ATimeoutKillsTheWholeProcessGroup) {
    TempFolder dir("planner-probe-test");
    const std::string pidFile = (dir.path() / "pid").string();
    ScopedEnv env("PLANNER_FIXTURE_PID_FILE", pidFile);
    ScopedEnv hang("PLANNER_FIXTURE_HANG", "1");
    // 3 s: long enough for the probe to reach create on a busy machine under a sanitizer.
    const ProbeResult probe = probeOutOfProcess(hostile("lingering_child"), 3.0);
    EXPECT_FALSE(probe.ok);
    EXPECT_TRUE(probe.timedOut);
    EXPECT_NE(probe.message.find("did not finish 'create' within 3 s"), std::string::npos) << probe.message;
    const pid_t child = readPid(pidFile);
    ASSERT_GT(child, 0) << "the module did not start its process within the timeout";
    for (int i = 0; i < 100 && running(child); ++i) ::usleep(10000);
    EXPECT_FALSE(running(child)) << "the module's process " << child << " keeps running";
    if (running(child)) ::kill(child, SIGKILL);
}

TEST(ProbeHostile, ARandomElfFileIsNotCalledAMissingFile) {
    TempFolder dir("planner-probe-test");
    const std::string path = (dir.path() / "librandom.so").string();
    writeRandomElf(path, 1);
    const ProbeResult probe = probeOutOfProcess(path);
    EXPECT_FALSE(probe.ok);
    EXPECT_EQ(probe.message.find("No such file"), std::string::npos) << probe.message;
    EXPECT_NE(probe.message.find("not a shared library"), std::string::npos) << probe.message;
    // A program is not a library either.
    fs::copy_file("/bin/true", dir.path() / "libtrue.so");
    const ProbeResult program = probeOutOfProcess((dir.path() / "libtrue.so").string());
    EXPECT_FALSE(program.ok);
    EXPECT_EQ(program.message.find("No such file"), std::string::npos) << program.message;
}

TEST(ProbeCache, ARunProbesOnlyNewOrChangedLibraries) {
    TempFolder dir("planner-probe-test");
    const fs::path modules = dir.path() / "modules";
    fs::create_directories(modules);
    fs::copy_file(std::string(PLANNER_FIXTURE_MODULE_DIR) + "/libecho.so", modules / "libecho.so");
    for (unsigned i = 0; i < 3; ++i) writeRandomElf((modules / ("libbogus" + std::to_string(i) + ".so")).string(), i);
    std::ofstream(modules / "libtext.so") << "not a library\n";
    ScopedEnv cacheFile("PLANNER_PROBE_CACHE", (dir.path() / "cache" / "probes.json").string());

    const auto first = discoverModules({modules.string()});
    ASSERT_EQ(first.size(), 5u);
    for (const auto& r : first) EXPECT_FALSE(r.fromCache) << r.descriptor.path;
    ASSERT_TRUE(fs::is_regular_file(dir.path() / "cache" / "probes.json"));

    const auto second = discoverModules({modules.string()});
    ASSERT_EQ(second.size(), first.size());
    for (size_t i = 0; i < second.size(); ++i) {
        EXPECT_TRUE(second[i].fromCache) << second[i].descriptor.path;
        EXPECT_EQ(second[i].ok, first[i].ok);
        EXPECT_EQ(second[i].message, first[i].message);
        EXPECT_EQ(second[i].descriptor.id, first[i].descriptor.id);
        EXPECT_EQ(second[i].descriptor.path, first[i].descriptor.path);
    }
    int ok = 0;
    for (const auto& r : second) ok += r.ok;
    EXPECT_EQ(ok, 1) << "the echo module, from the cache";

    // Same size, new content: probed again (the mtime changes too, but the CRC alone would do).
    writeRandomElf((modules / "libbogus1.so").string(), 99);
    const auto third = discoverModules({modules.string()});
    for (const auto& r : third)
        EXPECT_EQ(r.fromCache, r.descriptor.path.find("libbogus1.so") == std::string::npos) << r.descriptor.path;
}

TEST(ProbeCache, ACorruptCacheFileIsIgnored) {
    TempFolder dir("planner-probe-test");
    const std::string cache = (dir.path() / "probes.json").string();
    std::ofstream(cache) << "{ not json";
    ScopedEnv cacheFile("PLANNER_PROBE_CACHE", cache);
    const auto results = discoverModules({PLANNER_FIXTURE_MODULE_DIR});
    EXPECT_EQ(results.size(), 5u);
    for (const auto& r : results) EXPECT_FALSE(r.fromCache);
}

TEST(ProbeCache, ADuplicateModuleIdIsRefusedEvenFromTheCache) {
    TempFolder dir("planner-probe-test");
    for (const char* name : {"liba.so", "libb.so"})
        fs::copy_file(std::string(PLANNER_FIXTURE_MODULE_DIR) + "/libecho.so", dir.path() / name);
    ScopedEnv cacheFile("PLANNER_PROBE_CACHE", (dir.path() / "probes.json").string());
    for (int run = 0; run < 2; ++run) {
        const auto results = discoverModules({dir.path().string()});
        ASSERT_EQ(results.size(), 2u);
        EXPECT_TRUE(results[0].ok) << results[0].message;
        EXPECT_FALSE(results[1].ok);
        EXPECT_NE(results[1].message.find("already provided"), std::string::npos) << results[1].message;
    }
}

TEST(ModuleCrashReportDeathTest, ACrashingCommandIsReportedWithTheModulesName) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    std::string error;
    auto library = ModuleLibrary::open(hostile("crashing_call"), error);
    ASSERT_TRUE(library) << error;
    EXPECT_DEATH(
        {
            ModelStore store;
            BlockingMainThreadQueue queue;
            ModuleInstance module(library, store, queue);
            module.call("crash", planner::Json::object());
        },
        "module 'crashing-call' crashed with a segmentation fault in its command 'crash'");
}

TEST(ModuleCrashReportDeathTest, ACrashOnAModulesOwnThreadNamesItsLibrary) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    std::string error;
    auto library = ModuleLibrary::open(hostile("crashing_call"), error);
    ASSERT_TRUE(library) << error;
    EXPECT_DEATH(
        {
            ModelStore store;
            BlockingMainThreadQueue queue;
            ModuleInstance module(library, store, queue);
            module.call("crash-thread", planner::Json::object());
        },
        "a module crashed with a segmentation fault \\(in code of libhostile-crashing_call.so\\)");
}

// planner-cli as a user runs it: a module library dropped into PLANNER_MODULE_PATH appears
// without rebuilding anything, and bad libraries are listed as refused with their reasons.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "planner/json.h"
#include <memory>

namespace fs = std::filesystem;

namespace {

std::string runCommand(const std::string& command, int& exitCode) {
    std::string output;
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen((command + " 2>&1").c_str(), "r"), pclose);
    char buffer[4096];
    while (size_t n = fread(buffer, 1, sizeof buffer, pipe.get())) output.append(buffer, n);
    exitCode = WEXITSTATUS(pclose(pipe.release()));
    return output;
}

}  // namespace

TEST(PlannerCli, ADroppedInModuleAppearsAndBadOnesAreRefused) {
    const fs::path drop = fs::temp_directory_path() / ("planner-dropin-" + std::to_string(::getpid()));
    fs::create_directories(drop);
    fs::copy_file(std::string(PLANNER_FIXTURE_MODULE_DIR) + "/libecho.so", drop / "libdropped-echo.so",
                  fs::copy_options::overwrite_existing);
    fs::copy_file(std::string(PLANNER_FIXTURE_MODULE_DIR) + "/libfixture-wrong_abi.so", drop / "libdropped-old.so",
                  fs::copy_options::overwrite_existing);
    int code = -1;
    const std::string out =
        runCommand("PLANNER_MODULE_PATH=" + drop.string() + " " + PLANNER_BIN_DIR + "/planner-cli modules", code);
    fs::remove_all(drop);
    EXPECT_EQ(code, 0) << out;
    EXPECT_NE(out.find("echo\t1.0.0\tABI 1"), std::string::npos) << out;
    EXPECT_NE(out.find("REFUSED\tlibdropped-old.so was refused: it was built for module ABI 99.0"), std::string::npos) << out;
}

TEST(PlannerCli, AnUnknownModuleIsAClearError) {
    int code = 0;
    const std::string out = runCommand(std::string(PLANNER_BIN_DIR) + "/planner-cli run no-such-module --x 1", code);
    EXPECT_EQ(code, 1);
    EXPECT_NE(out.find("no module 'no-such-module'"), std::string::npos) << out;
}

// ------------------------------------------------------------------ issue 12: exit codes, --out, parsing

namespace {

std::string phantomRun(const std::string& flags, int& code) {
    const std::string src = PLANNER_SOURCE_DIR;
    return runCommand(std::string(PLANNER_BIN_DIR) + "/planner-cli run fat-grafting --model " + src +
                          "/resources/models/phantom-head.ply --units mm --markers " + src +
                          "/resources/models/phantom-left-cheek.mrk.json " + flags,
                      code);
}

fs::path freshDir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("planner-cli-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

}  // namespace

TEST(PlannerCli, ARunThatDidNotConvergeExitsThreeAndSaysWhy) {
    const fs::path dir = freshDir("not-converged");
    int code = -1;
    const std::string out = phantomRun("--volume-cm3 10 --max-iterations 1 --out " + (dir / "out").string(), code);
    EXPECT_EQ(code, 3) << out;
    EXPECT_NE(out.find("did not converge"), std::string::npos) << out;
    std::ifstream in(dir / "out" / "report.json");
    ASSERT_TRUE(in) << out;  // written (the volume was reached), and marked
    const planner::Json report = planner::Json::parse(in);
    EXPECT_EQ(report.value("converged", true), false) << report.dump();
    fs::remove_all(dir);
}

TEST(PlannerCli, TheOutputFolderIsCheckedBeforeAnyWork) {
    const fs::path dir = freshDir("bad-out");
    std::ofstream(dir / "a-file") << "x";
    int code = -1;
    // The model does not exist either: the --out problem must be the one reported, first.
    const std::string out = runCommand(std::string(PLANNER_BIN_DIR) + "/planner-cli run fat-grafting --model " +
                                           (dir / "no-such-model.ply").string() + " --markers m.mrk.json --volume-cm3 1 --out " +
                                           (dir / "a-file").string(),
                                       code);
    EXPECT_EQ(code, 1) << out;
    EXPECT_NE(out.find("is not a folder"), std::string::npos) << out;
    EXPECT_EQ(out.find("no-such-model"), std::string::npos) << out;
    fs::remove_all(dir);
}

TEST(PlannerCli, BadNumbersAndRepeatedFlagsAreUsageErrorsWithTheirOwnMessage) {
    const fs::path dir = freshDir("usage");
    const std::string o = " --out " + (dir / "out").string();
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"--volume-cm3 0x10" + o, "--volume-cm3 must be a decimal number"},
        {"--volume-cm3 10 --volume-cm3 5" + o, "--volume-cm3 is given more than once"},
        {"--volume-cm3 10 --scale inf" + o, "--scale must be a decimal number"},
        {"--volume-cm3=10abc" + o, "not \"10abc\""},
    };
    for (const auto& [flags, expected] : cases) {
        int code = -1;
        const std::string out = phantomRun(flags, code);
        EXPECT_EQ(code, 2) << flags << "\n" << out;
        EXPECT_NE(out.find(expected), std::string::npos) << flags << "\n" << out;
        EXPECT_EQ(out.find("json.exception"), std::string::npos) << out;
    }
    EXPECT_FALSE(fs::exists(dir / "out"));
    for (const char* steps : {"2.9", "1e12", "10abc"}) {
        int code = -1;
        const std::string out = runCommand(std::string(PLANNER_BIN_DIR) +
                                               "/planner-cli run physics-scenarios --scenario particle-box --steps " + steps,
                                           code);
        EXPECT_EQ(code, 2) << steps << "\n" << out;
        EXPECT_NE(out.find("--steps must be"), std::string::npos) << out;
    }
    fs::remove_all(dir);
}

// A module's JSON type error is no message for a user (the SDK glue's error boundary).
TEST(PlannerCli, ALibraryExceptionInAModuleIsAnInternalErrorWithItsDetailLogged) {
    const fs::path dir = freshDir("script");
    const fs::path script = dir / "bad-steps.json";
    std::ofstream(script) << R"({"module": "physics-scenarios", "steps": [
        {"call": "scenario.run", "args": {"scenario": "particle-box", "steps": "ten"}}]})";
    int code = -1;
    const std::string out = runCommand(std::string(PLANNER_BIN_DIR) + "/planner-cli run " + script.string(), code);
    EXPECT_EQ(code, 1) << out;
    const auto last = out.rfind("planner-cli: ");
    ASSERT_NE(last, std::string::npos) << out;
    const std::string message = out.substr(last);
    EXPECT_NE(message.find("internal error in command \"scenario.run\""), std::string::npos) << out;
    EXPECT_EQ(message.find("json.exception"), std::string::npos) << out;
    EXPECT_NE(out.find("[error]"), std::string::npos) << out;  // the detail, in the log
    fs::remove_all(dir);
}

// A script's wrongly typed value used to come back as the JSON library's "type must be number".
TEST(PlannerCli, AScriptValueOfTheWrongTypeIsNamed) {
    const fs::path dir = freshDir("script-type");
    const fs::path script = dir / "bad-scale.json";
    std::ofstream(script) << R"({"module": "fat-grafting", "steps": [{"load_model": ")" << PLANNER_SOURCE_DIR
                          << R"(/resources/models/phantom-head.ply", "scale": "big"}]})";
    int code = -1;
    const std::string out = runCommand(std::string(PLANNER_BIN_DIR) + "/planner-cli run " + script.string(), code);
    EXPECT_EQ(code, 1) << out;
    EXPECT_NE(out.find("\"scale\" must be a number"), std::string::npos) << out;
    EXPECT_EQ(out.find("json.exception"), std::string::npos) << out;
    fs::remove_all(dir);
}

// ------------------------------------------------------------------ issue 12: module crashes contained

namespace {

// Runs `command` with stdout and stderr apart.
std::string runSplit(const std::string& command, const fs::path& dir, int& exitCode, std::string& errors) {
    const fs::path errFile = dir / "stderr.txt";
    std::string output;
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen((command + " 2>" + errFile.string()).c_str(), "r"), pclose);
    char buffer[4096];
    while (size_t n = fread(buffer, 1, sizeof buffer, pipe.get())) output.append(buffer, n);
    exitCode = WEXITSTATUS(pclose(pipe.release()));
    std::ifstream in(errFile);
    errors.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return output;
}

// A folder holding only the crashing module, and a script that prints its "hello" and then
// calls `method`.
std::string crashingScript(const fs::path& dir, const std::string& method) {
    fs::create_directories(dir / "modules");
    fs::copy_file(std::string(PLANNER_HOSTILE_MODULE_DIR) + "/libhostile-crashing_call.so",
                  dir / "modules" / "libhostile-crashing_call.so", fs::copy_options::overwrite_existing);
    const fs::path script = dir / (method + ".json");
    std::ofstream(script) << R"({"module": "crashing-call", "steps": [{"call": "hello", "print": true}, {"call": ")"
                          << method << R"("}]})";
    return "PLANNER_MODULE_PATH=" + (dir / "modules").string() + " PLANNER_PROBE_CACHE=" + (dir / "cache.json").string() +
           " " + PLANNER_BIN_DIR + "/planner-cli run " + script.string();
}

}  // namespace

// A crash in a module's call used to take planner-cli down with it (only the crash report was
// printed). The run is now a child process: the CLI survives, names the module and its call,
// exits 4, and stdout holds only whole values (not the half value the module printed itself).
TEST(PlannerCli, AModuleCrashingInItsCallIsContainedAndNamed) {
    const fs::path dir = freshDir("crash");
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"crash", "planner-cli: module 'crashing-call' crashed with a segmentation fault in its command 'crash'"},
        {"crash-thread", "planner-cli: module 'crashing-call' crashed with a segmentation fault (in code of "
                         "libhostile-crashing_call.so)"}};
    for (const auto& [method, expected] : cases) {
        int code = -1;
        std::string errors;
        const std::string out = runSplit(crashingScript(dir, method), dir, code, errors);
        EXPECT_EQ(code, 4) << method << "\n" << errors;
        EXPECT_NE(errors.find(expected), std::string::npos) << errors;
        EXPECT_NE(errors.find("the run was stopped"), std::string::npos) << errors;
        const planner::Json printed = planner::Json::parse(out, nullptr, false);
        EXPECT_EQ(printed, planner::Json({{"hello", "world"}})) << out;
    }
    fs::remove_all(dir);
}

// A module call that never returns is stopped at --timeout-s (its whole process group), named.
// The limit leaves room for a sanitizer build on a busy machine to load the module and reach the
// loop (at 1 s the CI's AddressSanitizer run was stopped before the script's first command ended).
TEST(PlannerCli, AModuleThatNeverReturnsIsStoppedAtTheTimeout) {
    const fs::path dir = freshDir("loop");
    int code = -1;
    std::string errors;
    const std::string out = runSplit(crashingScript(dir, "loop") + " --timeout-s 6", dir, code, errors);
    EXPECT_EQ(code, 4) << errors;
    EXPECT_NE(errors.find("planner-cli: module 'crashing-call' did not finish within 6 s (it was in its command 'loop')"),
              std::string::npos)
        << errors;
    EXPECT_EQ(planner::Json::parse(out, nullptr, false), planner::Json({{"hello", "world"}})) << out;
    for (const char* bad : {" --timeout-s 0x10", " --timeout-s 0", " --timeout-s 1 --timeout-s 2"}) {
        const std::string usage = runSplit(crashingScript(dir, "loop") + bad, dir, code, errors);
        EXPECT_EQ(code, 2) << bad << "\n" << errors;
        EXPECT_NE(errors.find("--timeout-s"), std::string::npos) << errors;
    }
    fs::remove_all(dir);
}

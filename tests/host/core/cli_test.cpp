// planner-cli as a user runs it: a module library dropped into PLANNER_MODULE_PATH appears
// without rebuilding anything, and bad libraries are listed as refused with their reasons.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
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
    EXPECT_NE(out.find("REFUSED\tlibdropped-old.so was refused: it was built for module ABI version 99"), std::string::npos) << out;
}

TEST(PlannerCli, AnUnknownModuleIsAClearError) {
    int code = 0;
    const std::string out = runCommand(std::string(PLANNER_BIN_DIR) + "/planner-cli run no-such-module --x 1", code);
    EXPECT_EQ(code, 1);
    EXPECT_NE(out.find("no module 'no-such-module'"), std::string::npos) << out;
}

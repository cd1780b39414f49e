// planner-cli's habits (issue 15): --version, a module's --help from its flag table, stdout for
// what was asked (JSON, help, version) and stderr for everything else.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <string>

namespace fs = std::filesystem;

namespace {

struct Ran {
    int code = -1;
    std::string out, err;
};

Ran cli(const std::string& arguments) {
    const fs::path errFile = fs::temp_directory_path() / ("planner-cli-conv-" + std::to_string(::getpid()) + ".err");
    Ran r;
    const std::string command = std::string(PLANNER_BIN_DIR) + "/planner-cli " + arguments + " 2>" + errFile.string();
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
    char buffer[4096];
    while (size_t n = fread(buffer, 1, sizeof buffer, pipe.get())) r.out.append(buffer, n);
    r.code = WEXITSTATUS(pclose(pipe.release()));
    std::ifstream in(errFile);
    r.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    fs::remove(errFile);
    return r;
}

}  // namespace

TEST(CliConventions, VersionIsTheProjectsOnStdout) {
    const Ran r = cli("--version");
    EXPECT_EQ(r.code, 0);
    EXPECT_TRUE(std::regex_match(r.out, std::regex("planner-cli [0-9]+\\.[0-9]+\\.[0-9]+\n"))) << r.out;
    EXPECT_EQ(r.err, "");
}

TEST(CliConventions, UsageAfterAMistakeGoesToStderrAndHelpToStdout) {
    const Ran none = cli("");
    EXPECT_EQ(none.code, 2);
    EXPECT_EQ(none.out, "");
    EXPECT_NE(none.err.find("usage:"), std::string::npos);
    const Ran unknown = cli("frobnicate");
    EXPECT_EQ(unknown.code, 2);
    EXPECT_EQ(unknown.out, "");
    const Ran help = cli("--help");
    EXPECT_EQ(help.code, 0);
    EXPECT_NE(help.out.find("exit codes: 0 done, 1 refused input"), std::string::npos) << help.out;
}

TEST(CliConventions, AModulesHelpListsItsFlagsWithUnitsRangesDefaultsAndTheExitCodes) {
    const Ran fat = cli("run fat-grafting --help");
    EXPECT_EQ(fat.code, 0) << fat.err;
    for (const char* line : {"usage: planner-cli run fat-grafting --model FILE --markers FILE --volume-cm3 CM3 --out DIR",
                             "--volume-cm3 CM3", "required, cm3, -5000..5000", "--feather-mm MM", "mm, 0..30, default 10",
                             "--solver equilibrium|xpbd|pbd-thesis", "exit codes: 0 done", "3 not converged"})
        EXPECT_NE(fat.out.find(line), std::string::npos) << line << "\n" << fat.out;
    EXPECT_EQ(fat.err.find("usage"), std::string::npos) << fat.err;

    const Ran cmp = cli("run compare --help");
    EXPECT_EQ(cmp.code, 0) << cmp.err;
    EXPECT_NE(cmp.out.find("--keep-fraction X"), std::string::npos) << cmp.out;
    EXPECT_NE(cmp.out.find("0.3..1, default 0.9"), std::string::npos) << cmp.out;
    // --help wins over the other flags, even wrong ones: it is what the user asked for.
    EXPECT_EQ(cli("run compare --no-such 1 --help").code, 0);
}

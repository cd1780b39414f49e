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

#include "planner/json.h"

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

namespace {

std::string sha256sum(const std::string& path) {
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(("sha256sum '" + path + "'").c_str(), "r"), pclose);
    char hex[65] = {};
    if (fread(hex, 1, 64, pipe.get()) != 64) return "";
    return hex;
}

planner::Json readJson(const fs::path& path) {
    std::ifstream in(path);
    return planner::Json::parse(in, nullptr, false);
}

}  // namespace

// report.json says which tool made it from which files (issue 15 item 6, docs/REPORT.md); the
// hashes are checked against sha256sum, another implementation.
TEST(CliConventions, TheReportNamesItsSchemaToolAndInputsWithTheirHashes) {
    const std::string src = PLANNER_SOURCE_DIR;
    const std::string model = src + "/resources/models/phantom-head.ply";
    const std::string markers = src + "/resources/models/phantom-left-cheek.mrk.json";
    const fs::path out = fs::temp_directory_path() / ("planner-report-" + std::to_string(::getpid()));
    fs::remove_all(out);
    const Ran fat = cli("run fat-grafting --model " + model + " --units mm --markers " + markers +
                        " --volume-cm3 10 --out " + (out / "fg").string());
    ASSERT_EQ(fat.code, 0) << fat.err;
    EXPECT_TRUE(planner::Json::accept(fat.out)) << "stdout holds only JSON:\n" << fat.out;
    const planner::Json r = readJson(out / "fg" / "report.json");
    const std::string version = cli("--version").out;
    EXPECT_EQ(r.value("schema_version", 0), 1);
    EXPECT_EQ("planner-cli " + r["tool"].value("version", std::string()) + "\n", version);
    EXPECT_EQ(r["inputs"]["model"]["sha256"], sha256sum(model));
    EXPECT_EQ(r["inputs"]["model"]["unit"], "mm");
    EXPECT_EQ(r["inputs"]["model"]["scale"], 1.0);
    EXPECT_EQ(r["inputs"]["markers"]["sha256"], sha256sum(markers));
    EXPECT_EQ(r["inputs"]["model"]["path"], fs::canonical(model).string());
    for (const char* key : {"requested_cm3", "injected_cm3", "volume_before_cm3", "volume_after_cm3"}) {
        EXPECT_TRUE(r["volumes_explained"].contains(key)) << key;
        EXPECT_TRUE(r.contains(key)) << key;
    }

    const std::string result = (out / "fg" / "result.ply").string();
    const Ran cmp = cli("run compare --a " + model + " --b " + result + " --units mm --markers " + markers +
                        " --out " + (out / "cmp").string());
    ASSERT_EQ(cmp.code, 0) << cmp.err;
    EXPECT_TRUE(planner::Json::accept(cmp.out)) << cmp.out;
    const planner::Json c = readJson(out / "cmp" / "report.json");
    EXPECT_EQ(c.value("schema_version", 0), 1);
    EXPECT_EQ(c["tool"]["module"], "compare");
    EXPECT_EQ(c["inputs"]["a"]["sha256"], sha256sum(model));
    EXPECT_EQ(c["inputs"]["b"]["sha256"], sha256sum(result));
    EXPECT_EQ(c["inputs"]["markers"]["sha256"], sha256sum(markers));
    EXPECT_TRUE(c["volumes_explained"].contains("volume_between_cm3"));
    fs::remove_all(out);
}

// planner-cli's own flags of `run` are checked like the module's: a wrong one is a usage error.
TEST(CliConventions, ProgressAndReturnParameterFlagsAreCheckedAndXmlIsADescription) {
    const Ran bad = cli("run fat-grafting --progress loud --help");
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("--progress must be text, slicer or none"), std::string::npos) << bad.err;
    EXPECT_EQ(cli("run fat-grafting --returnparameterfile").code, 2);
    const Ran xml = cli("run compare --xml");
    EXPECT_EQ(xml.code, 0) << xml.err;
    EXPECT_EQ(xml.out.rfind("<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<executable>", 0), 0u) << xml.out;
    EXPECT_NE(xml.out.find("<longflag>keep-fraction</longflag>"), std::string::npos);
    EXPECT_NE(xml.out.find("<channel>output</channel>"), std::string::npos);
}

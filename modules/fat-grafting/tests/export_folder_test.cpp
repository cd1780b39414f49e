// An export never deletes a file it did not write (issue 12): a tiny result written straight by
// writeExport, no simulation, into folders that already hold the user's files.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "logic/export_writer.h"
#include "planner/files/export_folder.h"
#include "test_scenes.h"

using namespace planner;
using namespace planner::fat_grafting;
namespace fs = std::filesystem;

namespace {

SimulationResult tinyResult(double lift = 0.0) {
    TriMesh m;
    m.V.resize(4, 3);
    m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1 + lift;
    m.F.resize(4, 3);
    m.F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
    SimulationResult r;
    r.ok = true;
    r.meshDm = m;
    r.closedBeforeM = m;
    r.closedAfterM = m;
    r.report = Json{{"module", "fat-grafting"}, {"status", "converged"}, {"converged", true}};
    r.energy = Json::object();
    return r;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

void put(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
}

struct ExportFolder : ::testing::Test {
    fs::path root;
    fs::path out;
    void SetUp() override {
        root = fs::path(fat_grafting::test::tempPath(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(root);
        fs::create_directories(root);
        out = root / "out";
    }
    void TearDown() override { fs::remove_all(root); }
    Json exportTo(const fs::path& dir, double lift = 0.0) { return writeExport(dir.string(), tinyResult(lift), {}, nullptr); }
    std::vector<std::string> temporaries() const {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(root))
            if (e.path().filename().string().find(".tmp-") != std::string::npos) names.push_back(e.path().filename().string());
        return names;
    }
};

}  // namespace

// The issue's case: a folder that looks like an earlier export (its report.json says
// "fat-grafting") and holds the user's consent.pdf and scans/ct.dcm. It was replaced whole.
TEST_F(ExportFolder, AForeignFileSurvivesAReexport) {
    put(out / "report.json", R"({"module": "fat-grafting"})");
    put(out / "consent.pdf", "%PDF signed");
    put(out / "scans" / "ct.dcm", "DICM");
    try {
        exportTo(out);
        FAIL() << "a folder with the user's files was written into";
    } catch (const ExportError& e) {
        EXPECT_NE(std::string(e.what()).find("consent.pdf"), std::string::npos) << e.what();
    }
    EXPECT_EQ(slurp(out / "consent.pdf"), "%PDF signed");
    EXPECT_EQ(slurp(out / "scans" / "ct.dcm"), "DICM");
    EXPECT_TRUE(temporaries().empty());
}

// A real export, then the surgeon adds a file to it: the next export must not delete it.
TEST_F(ExportFolder, AnEarlierExportWithAnAddedUserFileKeepsIt) {
    exportTo(out);
    const std::string before = slurp(out / "result.ply");
    put(out / "notes.txt", "keep me");
    EXPECT_THROW(exportTo(out, 0.5), ExportError);
    EXPECT_EQ(slurp(out / "notes.txt"), "keep me");
    EXPECT_EQ(slurp(out / "result.ply"), before);  // refused: nothing replaced either
    EXPECT_TRUE(temporaries().empty());
}

TEST_F(ExportFolder, AReexportReplacesItsOwnFilesAndWritesAManifest) {
    exportTo(out);
    const std::string before = slurp(out / "result.ply");
    exportTo(out, 0.5);
    EXPECT_NE(slurp(out / "result.ply"), before);
    const Json manifest = Json::parse(slurp(out / "export-manifest.json"));
    EXPECT_EQ(manifest["module"], "fat-grafting");
    EXPECT_EQ(manifest["files"].size(), 6u) << manifest.dump();
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(out)) ++entries;
    EXPECT_EQ(entries, 7u);
    EXPECT_TRUE(temporaries().empty());
}

TEST_F(ExportFolder, ForceReplacesOnlyTheExportsOwnFiles) {
    exportTo(out);
    put(out / "notes.txt", "keep me");
    put(out / "scans" / "ct.dcm", "DICM");
    const std::string before = slurp(out / "result.ply");
    writeExport(out.string(), tinyResult(0.5), {}, nullptr, /*force=*/true);
    EXPECT_NE(slurp(out / "result.ply"), before);
    EXPECT_EQ(slurp(out / "notes.txt"), "keep me");
    EXPECT_EQ(slurp(out / "scans" / "ct.dcm"), "DICM");
    const Json check = checkExportTarget(out.string(), true);
    EXPECT_EQ(check["foreign"], Json::array({"notes.txt", "scans"})) << check.dump();
    // Without force the check, run before any work, refuses the same folder.
    EXPECT_THROW(checkExportTarget(out.string(), false), ExportError);
}

TEST_F(ExportFolder, TheTargetIsCheckedBeforeAnyWork) {
    put(root / "file", "x");
    try {
        checkExportTarget((root / "file").string());
        FAIL();
    } catch (const ExportError& e) {
        EXPECT_NE(std::string(e.what()).find("not a folder"), std::string::npos) << e.what();
    }
    EXPECT_THROW(checkExportTarget((root / "file" / "below").string()), ExportError);
    EXPECT_NO_THROW(checkExportTarget((root / "new" / "deeper").string()));
    EXPECT_FALSE(fs::exists(root / "new"));  // a check creates nothing
    EXPECT_TRUE(temporaries().empty());
    exportTo(root / "new" / "deeper");  // the export creates the folders above it
    EXPECT_TRUE(fs::exists(root / "new" / "deeper" / "export-manifest.json"));
    writeExport((root / "slash").string() + "/", tinyResult(), {}, nullptr);  // "out/" is the folder "out"
    EXPECT_TRUE(fs::exists(root / "slash" / "export-manifest.json"));
    EXPECT_THROW(checkExportTarget("/"), ExportError);
}

// kill -9 in the middle of an export, as the writer of main left it: DIR.tmp-XXXXXX from
// mkdtemp with some of the files in it, and nothing that removes it. Old enough to be stale.
TEST_F(ExportFolder, AnOldUnmarkedTemporaryOfOursIsSwept) {
    std::string pattern = out.string() + ".tmp-XXXXXX";
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    const fs::path stale(pattern);
    put(stale / "result.ply", "ply half");
    put(stale / "region.json", "{}");
    fs::last_write_time(stale, fs::file_time_type::clock::now() - std::chrono::hours(2));
    // One with a file we never write is not ours to delete, whatever its age.
    std::string otherPattern = out.string() + ".tmp-XXXXXX";
    ASSERT_NE(::mkdtemp(otherPattern.data()), nullptr);
    const fs::path notOurs(otherPattern);
    put(notOurs / "thesis.docx", "mine");
    fs::last_write_time(notOurs, fs::file_time_type::clock::now() - std::chrono::hours(2));

    // A finished export (it has a manifest) under a name like a temporary is a copy, not a
    // temporary: it stays, however old.
    const fs::path copy = out.string() + ".tmp-backup";
    fs::create_directories(copy);
    put(copy / "result.ply", "ply whole");
    put(copy / "export-manifest.json", "{}");
    fs::last_write_time(copy, fs::file_time_type::clock::now() - std::chrono::hours(2));

    exportTo(out);
    EXPECT_FALSE(fs::exists(stale));
    EXPECT_EQ(slurp(notOurs / "thesis.docx"), "mine");
    EXPECT_EQ(slurp(copy / "result.ply"), "ply whole");
}

// A temporary made by the writer itself, whose process then died without cleaning up (kill -9):
// its marker names a process that has exited. (The child does nothing but exit, so that the
// test stays safe under the sanitizers; the marker is the writer's, with the dead pid.)
TEST_F(ExportFolder, ATemporaryOfAKilledExportIsSweptAndALiveOneIsNot) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) ::_exit(0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    const fs::path dead = files::makeExportTemporary(out, exportKind());
    Json marker = Json::parse(slurp(dead / files::temporaryMarkerName(exportKind())));
    ASSERT_EQ(marker["pid"], static_cast<long long>(::getpid()));
    const Json ours = marker;
    marker["pid"] = static_cast<long long>(child);
    put(dead / files::temporaryMarkerName(exportKind()), marker.dump());
    put(dead / "result.ply", "ply half");
    // Our pid, but another start time: a process of the past whose pid was given to us.
    const fs::path reused = files::makeExportTemporary(out, exportKind());
    Json past = ours;
    past["start"] = ours["start"].get<long long>() - 1;
    put(reused / files::temporaryMarkerName(exportKind()), past.dump());
    ASSERT_EQ(temporaries().size(), 2u);
    const fs::path live = files::makeExportTemporary(out, exportKind());  // this process: still running
    std::ofstream(live / "result.ply") << "ply being written";

    const auto swept = files::sweepStaleTemporaries(out, exportKind());
    EXPECT_EQ(swept.size(), 2u);
    EXPECT_TRUE(fs::exists(live / "result.ply"));
    EXPECT_EQ(temporaries().size(), 1u);
}

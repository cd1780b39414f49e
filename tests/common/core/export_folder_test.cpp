// One export-folder replacement for every module (issue 16): a user's file survives a re-export,
// a write that fails (or a process killed) mid-export leaves the old export whole, and the next
// export sweeps only its own kind's stale temporaries.
#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "file_bytes.h"
#include "planner/files/export_folder.h"
#include "planner/files/write_file_atomically.h"
#include "planner/json.h"

using namespace planner;
namespace fs = std::filesystem;

namespace {

const files::ExportKind kKind{"demo", {"result.ply", "report.json", "extra.csv"}};
const files::ExportKind kOther{"other", {"result.ply", "report.json"}};

using planner::test::fileBytes;

void put(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
}

struct ExportFolderTier : ::testing::Test {
    fs::path root, out;
    void SetUp() override {
        std::string pattern = (fs::temp_directory_path() / "planner-export-XXXXXX").string();
        ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
        root = pattern;
        out = root / "out";
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(root, ec);
    }
    // An export of `text` in result.ply and report.json (and extra.csv when asked).
    void exportText(const std::string& text, bool force = false, bool extra = false) {
        files::writeExportFolder(out, kKind, force, [&](const fs::path& tmp) {
            files::writeFileAtomically((tmp / "result.ply").string(), "ply " + text);
            files::writeFileAtomically((tmp / "report.json").string(), "{\"module\": \"demo\"}");
            std::vector<std::string> names{"result.ply", "report.json"};
            if (extra) {
                files::writeFileAtomically((tmp / "extra.csv").string(), "csv");
                names.insert(names.begin(), "extra.csv");
            }
            return names;
        });
    }
    std::vector<std::string> temporaries() const {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(root))
            if (e.path().filename().string().find(".tmp-") != std::string::npos) names.push_back(e.path().filename().string());
        return names;
    }
    std::vector<std::string> entries(const fs::path& dir) const {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }
};

}  // namespace

TEST_F(ExportFolderTier, AReexportReplacesTheWholeFolderAndDropsItsOwnStaleFiles) {
    exportText("one", false, /*extra=*/true);
    EXPECT_EQ(entries(out), (std::vector<std::string>{"export-manifest.json", "extra.csv", "report.json", "result.ply"}));
    exportText("two");
    EXPECT_EQ(fileBytes(out / "result.ply"), "ply two");
    // extra.csv was the earlier export's and this one did not write it: a stale result, gone.
    EXPECT_EQ(entries(out), (std::vector<std::string>{"export-manifest.json", "report.json", "result.ply"}));
    const Json manifest = Json::parse(fileBytes(out / files::kExportManifestName));
    EXPECT_EQ(manifest["module"], "demo");
    EXPECT_EQ(manifest["files"], Json::array({"result.ply", "report.json"}));
    EXPECT_TRUE(temporaries().empty());
}

TEST_F(ExportFolderTier, AUsersExtraFileSurvivesAReexport) {
    exportText("one", false, true);
    put(out / "notes.txt", "keep me");
    put(out / "scans" / "ct.dcm", "DICM");
    EXPECT_THROW(exportText("two"), files::ExportFolderError);  // refused without force
    EXPECT_EQ(fileBytes(out / "result.ply"), "ply one");
    exportText("two", /*force=*/true);
    EXPECT_EQ(fileBytes(out / "result.ply"), "ply two");
    EXPECT_EQ(fileBytes(out / "notes.txt"), "keep me");
    EXPECT_EQ(fileBytes(out / "scans" / "ct.dcm"), "DICM");
    EXPECT_FALSE(fs::exists(out / "extra.csv"));
    const auto found = files::checkExportTarget(out, kKind, true);
    EXPECT_EQ(found.foreign, (std::vector<std::string>{"notes.txt", "scans"}));
    EXPECT_TRUE(temporaries().empty());
}

// A manifest that lists the user's file does not make it ours: only the kind's names are owned.
TEST_F(ExportFolderTier, AnEditedManifestCannotClaimAUsersFile) {
    exportText("one");
    put(out / "thesis.docx", "mine");
    put(out / files::kExportManifestName, R"({"module": "demo", "files": ["result.ply", "thesis.docx"]})");
    exportText("two", true);
    EXPECT_EQ(fileBytes(out / "thesis.docx"), "mine");
}

TEST_F(ExportFolderTier, AWriteThatFailsMidExportLeavesTheOldExportWhole) {
    exportText("one");
    const auto before = entries(out);
    try {
        files::writeExportFolder(out, kKind, false, [&](const fs::path& tmp) -> std::vector<std::string> {
            files::writeFileAtomically((tmp / "result.ply").string(), "ply half");
            files::AtomicWriteOptions full;
            full.write = [](int, const char*, std::size_t) -> long {
                errno = ENOSPC;
                return -1;
            };
            files::writeFileAtomically((tmp / "report.json").string(), "{}", full);
            return {"result.ply", "report.json"};
        });
        FAIL() << "the failed export was not reported";
    } catch (const files::ExportFolderError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("export to " + out.string() + " failed"), std::string::npos) << what;
        EXPECT_NE(what.find("the disk is full"), std::string::npos) << what;
    }
    EXPECT_EQ(fileBytes(out / "result.ply"), "ply one");
    EXPECT_EQ(entries(out), before);
    EXPECT_TRUE(temporaries().empty());
}

// kill -9 in the middle of an export: the child is killed after writing one file into its
// temporary. The old export stays whole; the next export sweeps the dead run's temporary.
TEST_F(ExportFolderTier, AKilledExportLeavesTheOldOneAndItsTemporaryIsSweptNextTime) {
    exportText("one");
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        files::writeExportFolder(out, kKind, false, [&](const fs::path& tmp) -> std::vector<std::string> {
            files::writeFileAtomically((tmp / "result.ply").string(), "ply half");
            ::raise(SIGKILL);
            return {};
        });
        ::_exit(0);  // not reached
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(fileBytes(out / "result.ply"), "ply one");
    ASSERT_EQ(temporaries().size(), 1u);
    // Another module's temporary for the same folder, also of a dead process: not ours to sweep.
    const fs::path others = files::makeExportTemporary(out, kOther);
    Json marker = Json::parse(fileBytes(others / files::temporaryMarkerName(kOther)));
    marker["pid"] = static_cast<long long>(child);
    put(others / files::temporaryMarkerName(kOther), marker.dump());

    exportText("two");
    EXPECT_EQ(fileBytes(out / "result.ply"), "ply two");
    EXPECT_EQ(temporaries(), std::vector<std::string>{others.filename().string()});
    EXPECT_EQ(files::sweepStaleTemporaries(out, kOther), std::vector<fs::path>{others});
    EXPECT_TRUE(temporaries().empty());
}

TEST_F(ExportFolderTier, AStaleTemporaryHoldingAnythingElseIsNeverSwept) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) ::_exit(0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    const fs::path dead = files::makeExportTemporary(out, kKind);
    Json marker = Json::parse(fileBytes(dead / files::temporaryMarkerName(kKind)));
    marker["pid"] = static_cast<long long>(child);
    put(dead / files::temporaryMarkerName(kKind), marker.dump());
    put(dead / "result.ply", "ply half");
    put(dead / "thesis.docx", "mine");  // how it got there does not matter: it is not ours
    EXPECT_TRUE(files::sweepStaleTemporaries(out, kKind).empty());
    EXPECT_EQ(fileBytes(dead / "thesis.docx"), "mine");
    fs::remove(dead / "thesis.docx");
    EXPECT_EQ(files::sweepStaleTemporaries(out, kKind), std::vector<fs::path>{dead});
}

TEST_F(ExportFolderTier, FoldersAreNamedAndCheckedBeforeAnyWork) {
    EXPECT_THROW(files::exportFolderPath(""), files::ExportFolderError);
    EXPECT_THROW(files::exportFolderPath("/"), files::ExportFolderError);
    EXPECT_EQ(files::exportFolderPath((root / "a" / ".." / "out").string() + "/"), out);
    put(root / "file", "x");
    EXPECT_THROW(files::checkExportTarget(root / "file", kKind, false), files::ExportFolderError);
    EXPECT_NO_THROW(files::checkExportTarget(root / "new" / "deeper", kKind, false));
    EXPECT_FALSE(fs::exists(root / "new"));  // a check creates nothing
    EXPECT_TRUE(temporaries().empty());
}

// DIR a symbolic link to the user's folder: the export goes into that folder, the link stays.
TEST_F(ExportFolderTier, AnExportThroughASymbolicLinkKeepsTheLink) {
    const fs::path real = root / "real";
    fs::create_directories(real);
    fs::create_directory_symlink(real, out);
    exportText("one");
    exportText("two");
    EXPECT_TRUE(fs::is_symlink(out));
    EXPECT_EQ(fileBytes(real / "result.ply"), "ply two");
}

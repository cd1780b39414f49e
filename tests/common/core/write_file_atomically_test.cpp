// One atomic file write for the whole tree (issue 16): the old file survives any failure of the
// new one's write, a full disk says so, and nothing is left beside the file.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "file_bytes.h"
#include "planner/files/write_file_atomically.h"
#include "temp_folder.h"

using namespace planner;
namespace fs = std::filesystem;

namespace {

using planner::test::TempFolder;

using planner::test::fileBytes;

// write(2) that writes `budget` bytes in all, then fails with `error`: a disk filling up, or
// (EIO) a crash half-way as far as the file is concerned.
files::AtomicWriteOptions failingAfter(std::size_t budget, int error) {
    files::AtomicWriteOptions options;
    auto left = std::make_shared<std::size_t>(budget);
    options.write = [left, error](int fd, const char* data, std::size_t size) -> long {
        if (*left == 0) {
            errno = error;
            return -1;
        }
        const ssize_t n = ::write(fd, data, std::min(size, *left));
        if (n > 0) *left -= static_cast<std::size_t>(n);
        return static_cast<long>(n);
    };
    return options;
}

}  // namespace

TEST(WriteFileAtomically, ReplacesTheFileWholeAndLeavesNothingBeside) {
    TempFolder dir("planner-atomic");
    const fs::path file = dir.path() / "report.json";
    files::writeFileAtomically(file.string(), "old");
    files::writeFileAtomically(file.string(), std::string(3 << 20, 'n'));  // several write(2) chunks
    EXPECT_EQ(fileBytes(file), std::string(3 << 20, 'n'));
    EXPECT_EQ(dir.entries(), 1u);
    const auto perms = fs::status(file).permissions();
    EXPECT_NE(perms & fs::perms::owner_read, fs::perms::none);
    EXPECT_NE(perms & fs::perms::others_read, fs::perms::none) << "a document, not a private temporary (0600)";
}

TEST(WriteFileAtomically, AWriteThatFailsHalfWayLeavesTheOldFileIntact) {
    TempFolder dir("planner-atomic");
    const fs::path file = dir.path() / "plan.planner";
    files::writeFileAtomically(file.string(), "the previous session");
    try {
        files::writeFileAtomically(file.string(), std::string(100000, 'x'), failingAfter(50000, EIO));
        FAIL() << "the failed write was not reported";
    } catch (const files::FileWriteError& e) {
        EXPECT_EQ(e.error(), EIO);
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("previous file is untouched"), std::string::npos) << e.what();
    }
    EXPECT_EQ(fileBytes(file), "the previous session");
    EXPECT_EQ(dir.entries(), 1u) << "the temporary was left behind";
}

TEST(WriteFileAtomically, AFullDiskSaysSoAndLeavesTheOldFile) {
    TempFolder dir("planner-atomic");
    const fs::path file = dir.path() / "result.ply";
    files::writeFileAtomically(file.string(), "ply old");
    try {
        files::writeFileAtomically(file.string(), std::string(4096, 'x'), failingAfter(1000, ENOSPC));
        FAIL();
    } catch (const files::FileWriteError& e) {
        EXPECT_EQ(e.error(), ENOSPC);
        EXPECT_NE(std::string(e.what()).find("the disk is full"), std::string::npos) << e.what();
    }
    // A write(2) that makes no progress is a full device too, not an endless loop.
    files::AtomicWriteOptions stuck;
    stuck.write = [](int, const char*, std::size_t) -> long { return 0; };
    try {
        files::writeFileAtomically(file.string(), "new", stuck);
        FAIL();
    } catch (const files::FileWriteError& e) {
        EXPECT_EQ(e.error(), ENOSPC) << e.what();
    }
    EXPECT_EQ(fileBytes(file), "ply old");
    EXPECT_EQ(dir.entries(), 1u);
}

TEST(WriteFileAtomically, AMissingFolderIsNamedAndNothingIsCreated) {
    TempFolder dir("planner-atomic");
    const fs::path file = dir.path() / "absent" / "x.json";
    try {
        files::writeFileAtomically(file.string(), "{}");
        FAIL();
    } catch (const files::FileWriteError& e) {
        EXPECT_EQ(e.error(), ENOENT);
        EXPECT_NE(std::string(e.what()).find("cannot create a temporary file"), std::string::npos) << e.what();
    }
    EXPECT_EQ(dir.entries(), 0u);
}

// One atomic file write for the whole tree (issue 16): the old file survives any failure of the
// new one's write, a full disk says so, and nothing is left beside the file.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "planner/files/write_file_atomically.h"

using namespace planner;
namespace fs = std::filesystem;

namespace {

struct TempDir {
    fs::path path;
    TempDir() {
        std::string pattern = (fs::temp_directory_path() / "planner-atomic-XXXXXX").string();
        if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
        path = pattern;
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    std::size_t entries() const {
        std::size_t n = 0;
        for ([[maybe_unused]] const auto& e : fs::directory_iterator(path)) ++n;
        return n;
    }
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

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
    TempDir dir;
    const fs::path file = dir.path / "report.json";
    files::writeFileAtomically(file.string(), "old");
    files::writeFileAtomically(file.string(), std::string(3 << 20, 'n'));  // several write(2) chunks
    EXPECT_EQ(slurp(file), std::string(3 << 20, 'n'));
    EXPECT_EQ(dir.entries(), 1u);
    const auto perms = fs::status(file).permissions();
    EXPECT_NE(perms & fs::perms::owner_read, fs::perms::none);
    EXPECT_NE(perms & fs::perms::others_read, fs::perms::none) << "a document, not a private temporary (0600)";
}

TEST(WriteFileAtomically, AWriteThatFailsHalfWayLeavesTheOldFileIntact) {
    TempDir dir;
    const fs::path file = dir.path / "plan.planner";
    files::writeFileAtomically(file.string(), "the previous session");
    try {
        files::writeFileAtomically(file.string(), std::string(100000, 'x'), failingAfter(50000, EIO));
        FAIL() << "the failed write was not reported";
    } catch (const files::FileWriteError& e) {
        EXPECT_EQ(e.error(), EIO);
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("previous file is untouched"), std::string::npos) << e.what();
    }
    EXPECT_EQ(slurp(file), "the previous session");
    EXPECT_EQ(dir.entries(), 1u) << "the temporary was left behind";
}

TEST(WriteFileAtomically, AFullDiskSaysSoAndLeavesTheOldFile) {
    TempDir dir;
    const fs::path file = dir.path / "result.ply";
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
    EXPECT_EQ(slurp(file), "ply old");
    EXPECT_EQ(dir.entries(), 1u);
}

TEST(WriteFileAtomically, AMissingFolderIsNamedAndNothingIsCreated) {
    TempDir dir;
    const fs::path file = dir.path / "absent" / "x.json";
    try {
        files::writeFileAtomically(file.string(), "{}");
        FAIL();
    } catch (const files::FileWriteError& e) {
        EXPECT_EQ(e.error(), ENOENT);
        EXPECT_NE(std::string(e.what()).find("cannot create a temporary file"), std::string::npos) << e.what();
    }
    EXPECT_EQ(dir.entries(), 0u);
}

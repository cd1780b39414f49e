// Input files: only regular files are read, within a size limit checked before allocation; a
// FIFO is refused without waiting for a writer. And the CRC-32 sessions and the probe cache use.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "planner/checksum.h"
#include "planner/geometry/markups.h"
#include "planner/read_file.h"
#include "temp_folder.h"

using namespace planner;
namespace fs = std::filesystem;

namespace {

using planner::test::TempFolder;

std::string readError(const std::string& path, std::uint64_t limit = 1000) {
    try {
        readRegularFile(path, limit, "test file");
    } catch (const FileReadError& e) {
        return e.what();
    }
    return "(it was read)";
}

}  // namespace

TEST(ReadRegularFile, ReadsAPlainFileWhole) {
    TempFolder dir("planner-read-file");
    const std::string path = (dir.path() / "a.txt").string();
    std::ofstream(path, std::ios::binary) << std::string("abc\0def", 7);
    EXPECT_EQ(readRegularFile(path, 7, "test file"), std::string("abc\0def", 7));
}

TEST(ReadRegularFile, RefusesFifosDevicesFoldersAndMissingFiles) {
    TempFolder dir("planner-read-file");
    const std::string fifo = (dir.path() / "fifo").string();
    ASSERT_EQ(0, ::mkfifo(fifo.c_str(), 0600));
    EXPECT_NE(readError(fifo).find("named pipe (FIFO), not a regular file"), std::string::npos) << readError(fifo);
    EXPECT_NE(readError("/dev/zero").find("character device"), std::string::npos) << readError("/dev/zero");
    EXPECT_NE(readError(dir.path().string()).find("folder"), std::string::npos);
    EXPECT_NE(readError((dir.path() / "absent").string()).find("no such file"), std::string::npos);
}

TEST(ReadRegularFile, RefusesAFileOverTheLimitBeforeReadingIt) {
    TempFolder dir("planner-read-file");
    const std::string path = (dir.path() / "big").string();
    std::ofstream(path) << std::string(1001, 'x');
    EXPECT_NE(readError(path, 1000).find("1001 bytes, more than a test file may be"), std::string::npos)
        << readError(path, 1000);
    EXPECT_EQ(readRegularFile(path, 1001, "test file").size(), 1001u);
}

TEST(ReadRegularFile, MarkupsReaderUsesIt) {
    TempFolder dir("planner-read-file");
    const std::string fifo = (dir.path() / "m.mrk.json").string();
    ASSERT_EQ(0, ::mkfifo(fifo.c_str(), 0600));
    EXPECT_THROW(geometry::readMarkups(fifo), geometry::MarkupsError);
    try {
        geometry::readMarkups("/dev/zero");
        FAIL() << "/dev/zero read as markups";
    } catch (const geometry::MarkupsError& e) {
        EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
    const std::string huge = (dir.path() / "huge.mrk.json").string();
    std::ofstream(huge) << "{";
    fs::resize_file(huge, kMaxMarkupsFileBytes + 1);  // sparse
    try {
        geometry::readMarkups(huge);
        FAIL() << "an oversized markups file was read";
    } catch (const geometry::MarkupsError& e) {
        EXPECT_NE(std::string(e.what()).find("more than a markups file may be"), std::string::npos) << e.what();
    }
}

TEST(Crc32, MatchesTheStandardCheckValue) {
    // The CRC-32/ISO-HDLC check value (zlib.crc32(b"123456789")).
    EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u);
    EXPECT_EQ(crc32("", 0), 0u);
    // Continuing a CRC over pieces equals the CRC of the whole, across the 8-byte fast path.
    const std::string text = "The quick brown fox jumps over the lazy dog, twice over.";
    EXPECT_EQ(crc32(text.data() + 13, text.size() - 13, crc32(text.data(), 13)), crc32(text.data(), text.size()));
    EXPECT_EQ(crc32("The quick brown fox jumps over the lazy dog", 43), 0x414FA339u);
}

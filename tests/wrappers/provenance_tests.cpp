// SHA-256 against the FIPS 180-4 examples and sha256sum's answer for a file.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "planner/io/mesh_io.h"
#include "planner/io/provenance.h"

using planner::io::fileSha256Hex;
using planner::io::sha256Hex;

TEST(Provenance, Sha256OfTheStandardsExamples) {
    EXPECT_EQ(sha256Hex("", 0), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(sha256Hex("abc", 3), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    const std::string two = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";  // 56 bytes: a second block
    EXPECT_EQ(sha256Hex(two.data(), two.size()), "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Provenance, AFileIsHashedInChunksAsAWhole) {
    const auto path = std::filesystem::temp_directory_path() / ("planner-sha-" + std::to_string(::getpid()));
    const std::string million(1000000, 'a');  // crosses the 64 KiB read chunks
    std::ofstream(path, std::ios::binary) << million;
    EXPECT_EQ(fileSha256Hex(path.string()), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
    std::filesystem::remove(path);
    EXPECT_EQ(fileSha256Hex(path.string()), "");
    EXPECT_NE(std::string(planner::io::plannerVersion()), "");
}

// report.json names the model as it was read, not as the file is at export time: readMesh hashes
// the bytes it read, and describeInputModel takes that hash from the model's source.
TEST(Provenance, TheModelIsNamedByTheBytesReadNotTheFileAtExportTime) {
    const auto path = std::filesystem::temp_directory_path() / ("planner-sha-" + std::to_string(::getpid()) + ".obj");
    std::ofstream(path, std::ios::binary) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    const planner::io::ImportedMesh imported = planner::io::readMesh(path.string());
    const std::string atLoad = fileSha256Hex(path.string());
    EXPECT_EQ(imported.sha256, atLoad);
    std::ofstream(path, std::ios::binary | std::ios::app) << "# edited after loading\n";
    ASSERT_NE(fileSha256Hex(path.string()), atLoad);
    const planner::Json source{{"path", path.string()}, {"unit", "dm"}, {"scale", 1.0}, {"sha256", imported.sha256}};
    EXPECT_EQ(planner::io::describeInputModel(source)["sha256"], atLoad);
    // A source that recorded no hash (a session of an earlier version): the file as it is now.
    EXPECT_EQ(planner::io::describeInputModel({{"path", path.string()}})["sha256"], fileSha256Hex(path.string()));
    std::filesystem::remove(path);
}

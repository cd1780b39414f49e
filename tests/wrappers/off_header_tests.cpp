// OFF counts of 4e9 (issue 12): refused with a message before anything is allocated for them
// (assimp reserved them first and threw std::bad_alloc).
#include <gtest/gtest.h>

#include "io_test_helpers.h"
#include "planner/io/mesh_io.h"

namespace planner::io {
namespace {

TEST(OffHeader, HugeCountsAreRefusedBeforeAllocation) {
    test::TempFolder tmp;
    const std::string huge = tmp.write("huge.off", "OFF\n4000000000 4000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    const std::string message = test::meshReadError(huge);
    EXPECT_NE(message.find("announces 4000000000 vertices and 4000000000 faces"), std::string::npos) << message;
    const std::string tooMany = tmp.write("short.off", "# a comment\nOFF\n1000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    EXPECT_NE(test::meshReadError(tooMany).find("more than a file of"), std::string::npos) << test::meshReadError(tooMany);
    const std::string garbage = tmp.write("bad.off", "OFF\n-3 x 0\n");
    EXPECT_NE(test::meshReadError(garbage).find("not whole numbers"), std::string::npos) << test::meshReadError(garbage);
}

TEST(OffHeader, AnOrdinaryOffFileStillReads) {
    test::TempFolder tmp;
    const std::string ok = tmp.write("tri.off", "OFF\n# corners\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    const ImportedMesh m = readMesh(ok);
    EXPECT_EQ(m.mesh.vertexCount(), 3);
    EXPECT_EQ(m.mesh.triangleCount(), 1);
}

}  // namespace
}  // namespace planner::io

// Files that parse but are not whole: a text mesh cut inside its last number, a glTF triangle
// that assimp drops without a word, and inputs that are no regular files at all.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "io_test_helpers.h"
#include "planner/io/mesh_io.h"
#include "planner/read_file.h"

namespace planner::io {
namespace {

using planner::test::base64;
using planner::test::TempFolder;

// A tetrahedron as glTF with an embedded buffer; `lastIndex` is the last corner of the last
// triangle (3 is valid, 7 is past the 4 vertices).
std::string tetrahedronGltf(std::uint16_t lastIndex) {
    const float v[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    const std::uint16_t f[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, lastIndex};
    std::string buffer(reinterpret_cast<const char*>(v), sizeof v);
    buffer.append(reinterpret_cast<const char*>(f), sizeof f);
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"mode":4}]}],
"accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,0],"max":[1,1,1]},
             {"bufferView":1,"componentType":5123,"count":12,"type":"SCALAR"}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":24}],
"buffers":[{"byteLength":72,"uri":"data:application/octet-stream;base64,)" +
           base64(buffer) + R"("}]})";
}

}  // namespace

TEST(MeshIoIntegrity, AnAsciiPlyCutInsideItsLastIndexIsRefused) {
    TempFolder tmp;
    const std::string whole = "ply\nformat ascii 1.0\nelement vertex 12\nproperty float x\nproperty float y\n"
                              "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
                              "0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 0\n1 0 1\n0 1 1\n1 1 1\n2 0 0\n0 2 0\n0 0 2\n2 2 2\n"
                              "3 0 1 2\n3 9 10 11\n";
    EXPECT_NO_THROW(readMesh(tmp.write("whole.ply", whole)));
    // Cut 2 bytes early, "3 9 10 11\n" becomes "3 9 10 1": index 1 is valid, only the cut shows.
    const std::string cut = tmp.write("cut.ply", whole.substr(0, whole.size() - 2));
    EXPECT_NE(test::meshReadError(cut).find("truncated"), std::string::npos) << test::meshReadError(cut);
    // The line break alone is still enough.
    EXPECT_NO_THROW(readMesh(tmp.write("crlf.ply", whole.substr(0, whole.size() - 1) + "\r\n")));
}

TEST(MeshIoIntegrity, AnObjCutInsideItsLastFaceIsRefused) {
    TempFolder tmp;
    std::string whole;
    for (int i = 0; i < 12; ++i) whole += "v " + std::to_string(i) + " " + std::to_string(i * i) + " 1\n";
    whole += "f 1 2 3\nf 10 11 12\n";
    EXPECT_NO_THROW(readMesh(tmp.write("whole.obj", whole)));
    const std::string cut = tmp.write("cut.obj", whole.substr(0, whole.size() - 2));  // "f 10 11 1"
    EXPECT_NE(test::meshReadError(cut).find("truncated"), std::string::npos) << test::meshReadError(cut);
    // A last comment without a line break is harmless.
    EXPECT_NO_THROW(readMesh(tmp.write("comment.obj", whole + "# end")));
}

TEST(MeshIoIntegrity, AGltfTriangleWithAnIndexOutOfRangeIsNotDroppedSilently) {
    TempFolder tmp;
    const ImportedMesh good = readMesh(tmp.write("good.gltf", tetrahedronGltf(3)));
    EXPECT_EQ(good.mesh.F.rows(), 4);
    const std::string bad = tmp.write("bad.gltf", tetrahedronGltf(7));
    const std::string message = test::meshReadError(bad);
    EXPECT_NE(message.find("declares 4 triangles but only 3 could be read"), std::string::npos) << message;
}

TEST(MeshIoIntegrity, OnlyRegularFilesAreRead) {
    TempFolder tmp;
    const std::string fifo = tmp.file("pipe.ply");
    ASSERT_EQ(0, ::mkfifo(fifo.c_str(), 0600));
    EXPECT_NE(test::meshReadError(fifo).find("named pipe"), std::string::npos) << test::meshReadError(fifo);
    EXPECT_NE(test::meshReadError("/dev/zero").find("not a regular file"), std::string::npos) << test::meshReadError("/dev/zero");
    const std::string huge = tmp.write("huge.stl", "x");
    std::filesystem::resize_file(huge, kMaxMeshFileBytes + 1);  // sparse
    EXPECT_NE(test::meshReadError(huge).find("more than a mesh file may be"), std::string::npos) << test::meshReadError(huge);
    // A glTF whose buffer is a FIFO: assimp opens it itself, through the same check.
    const std::string fifoBuffer = tmp.file("buffer.bin");
    ASSERT_EQ(0, ::mkfifo(fifoBuffer.c_str(), 0600));
    std::string gltf = tetrahedronGltf(3);
    gltf.replace(gltf.find("data:application"), gltf.find("\"}]}") - gltf.find("data:application"), "buffer.bin");
    const std::string withFifo = tmp.write("fifo-buffer.gltf", gltf);
    EXPECT_NE(test::meshReadError(withFifo), "(it was read)");
}

}  // namespace planner::io

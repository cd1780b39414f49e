// Broken and hostile files: each must end in a MeshFileError that names the file and says what
// is wrong, never a crash or a huge allocation.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>

#include "io_test_helpers.h"
#include "planner/io/mesh_io.h"

namespace planner::io {
namespace {

using planner::test::TempFolder;

// Reads `path`, expects a MeshFileError whose message holds the path and `fragment`.
void expectFileError(const std::string& path, const std::string& fragment) {
    try {
        readMesh(path);
        ADD_FAILURE() << path << ": read without error, expected '" << fragment << "'";
    } catch (const MeshFileError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path), std::string::npos) << message;
        EXPECT_NE(message.find(fragment), std::string::npos) << "'" << fragment << "' not in: " << message;
    }
}

std::string plyHeader(const std::string& format, std::uint64_t vertices, std::uint64_t faces) {
    return "ply\nformat " + format + " 1.0\nelement vertex " + std::to_string(vertices) +
           "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(faces) +
           "\nproperty list uchar int vertex_indices\nend_header\n";
}

TEST(MeshIoErrors, MissingFileAndFolder) {
    TempFolder tmp;
    expectFileError(tmp.file("absent.ply"), "no such file");
    expectFileError(tmp.path().string(), "folder");
    expectFileError("/dev/null", "not a regular file");
}

TEST(MeshIoErrors, EmptyFile) {
    TempFolder tmp;
    for (const char* name : {"empty.ply", "empty.stl", "empty.obj", "empty.gltf"})
        expectFileError(tmp.write(name, ""), "empty");
}

TEST(MeshIoErrors, TruncatedBinaryPly) {
    TempFolder tmp;
    const std::string whole = test::readBytes([&] {
        writeMesh(tmp.file("whole.ply"), test::awkwardMesh(), MeshFormat::Ply);
        return tmp.file("whole.ply");
    }());
    expectFileError(tmp.write("cut-in-faces.ply", whole.substr(0, whole.size() - 5)), "truncated");
    const std::size_t dataStart = whole.find("end_header\n") + 11;
    expectFileError(tmp.write("cut-in-vertices.ply", whole.substr(0, dataStart + 30)), "truncated");
    expectFileError(tmp.write("cut-in-header.ply", whole.substr(0, dataStart - 20)), "end_header");
}

TEST(MeshIoErrors, TruncatedBinaryStl) {
    TempFolder tmp;
    writeMesh(tmp.file("whole.stl"), test::floatExactTetrahedron(), MeshFormat::Stl);
    const std::string whole = test::readBytes(tmp.file("whole.stl"));
    const std::string path = tmp.write("cut.stl", whole.substr(0, whole.size() - 20));
    expectFileError(path, "truncated");
    expectFileError(tmp.write("stub.stl", whole.substr(0, 50)), "truncated");
}

TEST(MeshIoErrors, NotAMesh) {
    TempFolder tmp;
    expectFileError(tmp.write("text.ply", "hello, I am not a mesh\n"), "not a PLY file");
    expectFileError(tmp.write("text.obj", "hello, I am not a mesh\n"), "not an OBJ mesh");
    expectFileError(tmp.write("notes.dat", "hello, I am not a mesh\n"), "cannot be read as a mesh");
    expectFileError(tmp.write("fake.gltf", "{\"this\": \"is json but no glTF\"}"), "cannot be read as a mesh");
    expectFileError(tmp.write("bad-header.ply", "ply\nformat ascii 1.0\nelement vertex x\nend_header\n"),
                    "element");
}

TEST(MeshIoErrors, PointsOrLinesOnly) {
    TempFolder tmp;
    const std::string cloud = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                              "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
    expectFileError(tmp.write("cloud.ply", cloud), "no triangles");
    expectFileError(tmp.write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\np 1\nf 1 2\n"), "no triangles");
}

TEST(MeshIoErrors, NonFiniteCoordinatesNameTheVertex) {
    TempFolder tmp;
    const std::string ply = plyHeader("ascii", 3, 1) + "0 0 0\n1 0 0\n0 nan 0\n3 0 1 2\n";
    expectFileError(tmp.write("nan.ply", ply), "vertex 2 has a NaN coordinate");
    expectFileError(tmp.write("inf.obj", "v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n"),
                    "vertex 1 has an infinite coordinate");

    // A binary STL with a NaN corner.
    TriMesh mesh = test::floatExactTetrahedron();
    writeMesh(tmp.file("ok.stl"), mesh, MeshFormat::Stl);
    std::string stl = test::readBytes(tmp.file("ok.stl"));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(&stl[84 + 12 + 4], &nan, 4);  // y of the first triangle's first corner
    expectFileError(tmp.write("nan.stl", stl), "triangle 0 corner 0 has a NaN coordinate");
}

TEST(MeshIoErrors, IndicesOutOfRange) {
    TempFolder tmp;
    expectFileError(tmp.write("far.ply", plyHeader("ascii", 3, 1) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
                    "face 0 refers to vertex 3");
    expectFileError(tmp.write("neg.ply", plyHeader("ascii", 3, 1) + "0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"),
                    "refers to vertex -1");
    expectFileError(tmp.write("far.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"), "refers to vertex 4");
    expectFileError(tmp.write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), "counts from 1");
    expectFileError(tmp.write("before.obj", "v 0 0 0\nf -1 -2 -3\n"), "before the first vertex");
}

TEST(MeshIoErrors, HostileHeaderCountsAreRefusedBeforeAllocating) {
    TempFolder tmp;
    // Four billion vertices announced, a few bytes present: must fail at once, not allocate 96 GB.
    expectFileError(tmp.write("huge-v.ply", plyHeader("binary_little_endian", 4000000000ull, 1) + std::string(64, '\0')),
                    "header announces 4000000000 vertex");
    expectFileError(tmp.write("huge-f.ply", plyHeader("binary_little_endian", 3, 3000000000ull) + std::string(64, '\0')),
                    "header announces 3000000000 face");
    expectFileError(tmp.write("huge-a.ply", plyHeader("ascii", 1ull << 62, 0) + "0 0 0\n"), "header announces");
    // A list length far beyond the data: runs out of bytes, no giant reservation.
    std::string lying = plyHeader("binary_little_endian", 3, 1) + std::string(36, '\0');
    lying += '\xff';
    expectFileError(tmp.write("long-list.ply", lying), "truncated");
}

// Every prefix of a valid file, and the file with each byte flipped, either reads or throws
// MeshFileError: nothing else escapes, nothing crashes (run under ASan to see the rest).
TEST(MeshIoErrors, EveryTruncationAndByteFlipEndsInAMeshFileErrorOrAMesh) {
    TempFolder tmp;
    for (MeshFormat format : {MeshFormat::Ply, MeshFormat::Stl, MeshFormat::Obj}) {
        const std::string name = format == MeshFormat::Ply ? "f.ply" : format == MeshFormat::Stl ? "f.stl" : "f.obj";
        writeMesh(tmp.file(name), test::awkwardMesh(), format);
        const std::string whole = test::readBytes(tmp.file(name));
        for (std::size_t length = 0; length < whole.size(); ++length) {
            const std::string path = tmp.write("cut-" + name, whole.substr(0, length));
            try {
                readMesh(path);
                // Text formats may end at a line break and still be whole; binary ones may not.
                EXPECT_NE(format, MeshFormat::Stl) << "prefix of " << length << " bytes read";
            } catch (const MeshFileError&) {
            }
        }
        for (std::size_t at = 0; at < whole.size(); ++at) {
            std::string flipped = whole;
            flipped[at] = static_cast<char>(flipped[at] ^ 0xA5);
            const std::string path = tmp.write("flip-" + name, flipped);
            try {
                const ImportedMesh m = readMesh(path);
                EXPECT_GT(m.mesh.triangleCount(), 0);
            } catch (const MeshFileError&) {
            }
        }
    }
}

}  // namespace
}  // namespace planner::io

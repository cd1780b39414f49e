// Vertex colours and texture coordinates in and out of every format that has room for them
// (issue 15).
#include <gtest/gtest.h>

#include <cstdint>

#include "io_test_helpers.h"

using namespace planner;
using namespace planner::io;
using planner::test::TempFolder;

namespace {

// The float-exact tetrahedron with a colour and a texture coordinate per vertex (float-exact
// too, as PLY stores them as float).
VertexAttributes tetrahedronAttributes() {
    VertexAttributes a;
    a.colours.resize(4, 4);
    a.colours << 255, 0, 0, 255,  //
        0, 255, 0, 255,           //
        0, 0, 255, 128,           //
        17, 34, 51, 255;
    a.uv.resize(4, 2);
    a.uv << 0, 0, 1, 0, 0, 1, 0.25, 0.75;
    a.textureImage = "skin.png";
    return a;
}

// A tetrahedron as glTF with COLOR_0 (float RGBA) and TEXCOORD_0 on its four vertices.
std::string colouredGltf() {
    const float v[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    const float c[16] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 1, 0.5f};
    const float t[8] = {0, 0, 1, 0, 0, 1, 0.5f, 0.5f};
    const std::uint16_t f[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    std::string buffer(reinterpret_cast<const char*>(v), sizeof v);
    buffer.append(reinterpret_cast<const char*>(c), sizeof c);
    buffer.append(reinterpret_cast<const char*>(t), sizeof t);
    buffer.append(reinterpret_cast<const char*>(f), sizeof f);
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0,"COLOR_0":1,"TEXCOORD_0":2},"indices":3,"mode":4}]}],
"accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,0],"max":[1,1,1]},
             {"bufferView":1,"componentType":5126,"count":4,"type":"VEC4"},
             {"bufferView":2,"componentType":5126,"count":4,"type":"VEC2"},
             {"bufferView":3,"componentType":5123,"count":12,"type":"SCALAR"}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":64},
               {"buffer":0,"byteOffset":112,"byteLength":32},{"buffer":0,"byteOffset":144,"byteLength":24}],
"buffers":[{"byteLength":168,"uri":"data:application/octet-stream;base64,)" +
           test::base64(buffer) + R"("}]})";
}

}  // namespace

TEST(VertexAttributes, PlyObjAndVtpGiveBackTheColoursAndTextureCoordinatesWritten) {
    TempFolder tmp;
    const TriMesh mesh = test::floatExactTetrahedron();
    WriteOptions options;
    options.attributes = tetrahedronAttributes();
    options.vertexScalar = {0.5, 1, 2, 3};
    options.normals = true;
    for (const MeshFormat format : {MeshFormat::Ply, MeshFormat::Obj, MeshFormat::Vtp}) {
        const std::string path = (tmp.path() / (std::string("tetra.") + formatName(format))).string();
        writeMesh(path, mesh, format, options);
        const ImportedMesh back = readMesh(path);
        SCOPED_TRACE(formatName(format));
        ASSERT_EQ(back.attributes.colours.rows(), 4);
        Eigen::MatrixXi got = back.attributes.colours.cast<int>(), want = options.attributes.colours.cast<int>();
        if (format == MeshFormat::Obj) {  // OBJ's v lines have no alpha: read back opaque
            want.col(3).setConstant(255);
        }
        EXPECT_EQ(got, want);
        ASSERT_EQ(back.attributes.uv.rows(), 4);
        EXPECT_EQ(back.attributes.uv, options.attributes.uv);
        EXPECT_EQ(back.attributes.textureImage, (tmp.path() / "skin.png").lexically_normal().string());
        EXPECT_EQ(back.mesh.V, mesh.V);
    }
    // The OBJ's material names the image, beside the OBJ.
    const std::string mtl = test::fileBytes((tmp.path() / "tetra.mtl").string());
    EXPECT_NE(mtl.find("map_Kd skin.png"), std::string::npos) << mtl;
}

TEST(VertexAttributes, AGltfsColoursAndTextureCoordinatesAreRead) {
    TempFolder tmp;
    const ImportedMesh m = readMesh(tmp.write("coloured.gltf", colouredGltf()));
    ASSERT_EQ(m.attributes.colours.rows(), 4);
    EXPECT_EQ(m.attributes.colours.row(0).cast<int>(), Eigen::RowVector4i(255, 0, 0, 255));
    EXPECT_EQ(m.attributes.colours.row(3).cast<int>(), Eigen::RowVector4i(255, 255, 255, 128));
    ASSERT_EQ(m.attributes.uv.rows(), 4);
    // assimp turns glTF's v-down into v-up (OBJ's convention): v' = 1 - v.
    EXPECT_DOUBLE_EQ(m.attributes.uv(1, 0), 1.0);
    EXPECT_DOUBLE_EQ(m.attributes.uv(2, 1), 0.0);
    EXPECT_DOUBLE_EQ(m.attributes.uv(3, 1), 0.5);
}

TEST(VertexAttributes, AnObjVertexOnATextureSeamKeepsItsFirstCoordinateAndSaysSo) {
    TempFolder tmp;
    const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\nvt 0.5 0.5\n"
                            "f 1/1 2/2 3/3\nf 2/5 4/4 3/3\n";
    const ImportedMesh m = readMesh(tmp.write("seam.obj", obj));
    ASSERT_EQ(m.attributes.uv.rows(), 4);
    EXPECT_EQ(m.attributes.uv.row(1), Eigen::RowVector2d(1, 0));
    ASSERT_FALSE(m.warnings.empty());
    EXPECT_NE(m.warnings.back().find("1 vertices have two texture coordinates"), std::string::npos) << m.warnings.back();
    EXPECT_EQ(m.attributes.colours.rows(), 0);  // no colours on its v lines
}

TEST(VertexAttributes, AttributesOfAnotherSizeAreRefusedOnWriting) {
    TempFolder tmp;
    WriteOptions options;
    options.attributes.colours.setConstant(3, 4, 255);  // the tetrahedron has 4 vertices
    EXPECT_THROW(writeMesh((tmp.path() / "bad.ply").string(), test::floatExactTetrahedron(), MeshFormat::Ply, options),
                 MeshFileError);
}

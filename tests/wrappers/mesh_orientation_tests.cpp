// Which way a scan faces (issue 12): a scan turned inside out is turned back, with a warning; one
// whose triangles face both ways is refused, naming an edge where they flip.
#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "io_test_helpers.h"
#include "planner/geometry/orientation.h"
#include "planner/geometry/volume.h"
#include "planner/io/mesh_io.h"
#include "test_paths.h"

using namespace planner;

namespace {

TriMesh insideOut(TriMesh m) {
    m.F.col(1).swap(m.F.col(2));
    return m;
}

}  // namespace

TEST(MeshOrientation, OutwardFluxIsThreeTimesTheVolumeOfAClosedSurface) {
    const TriMesh t = test::floatExactTetrahedron();
    EXPECT_NEAR(geometry::outwardFlux(t.V, t.F), 3.0 * geometry::signedVolume(t), 1e-12);
    EXPECT_GT(geometry::outwardFlux(t.V, t.F), 0.0);
    EXPECT_EQ(geometry::inconsistentEdges(t.F), 0);
}

TEST(MeshOrientation, AnInsideOutScanIsTurnedOutwardWithAWarning) {
    const test::TempFolder dir;
    const TriMesh outward = test::floatExactTetrahedron();
    const std::string path = dir.write("inside-out.ply", test::asciiPly(insideOut(outward)));
    io::ImportOptions options;
    options.unit = LengthUnit::Decimetre;
    const io::ImportedMesh read = io::readMesh(path, options);
    ASSERT_EQ(read.warnings.size(), 1u);
    EXPECT_NE(read.warnings[0].find("inward"), std::string::npos) << read.warnings[0];
    EXPECT_GT(geometry::signedVolume(read.mesh), 0.0);
    EXPECT_EQ(read.mesh.F, outward.F);
    // an outward one is read as it is, without a word
    const io::ImportedMesh plain = io::readMesh(dir.write("outward.ply", test::asciiPly(outward)), options);
    EXPECT_TRUE(plain.warnings.empty());
    EXPECT_EQ(plain.mesh.F, outward.F);
}

TEST(MeshOrientation, TrianglesFacingBothWaysAreRefusedNamingAnEdge) {
    const test::TempFolder dir;
    TriMesh mixed = test::floatExactTetrahedron();
    std::swap(mixed.F(3, 1), mixed.F(3, 2));  // one face turned over
    EXPECT_EQ(geometry::inconsistentEdges(mixed.F), 3);
    const std::string path = dir.write("mixed.ply", test::asciiPly(mixed));
    try {
        io::readMesh(path, io::ImportOptions{});
        FAIL() << "a mesh facing both ways was read";
    } catch (const io::MeshFileError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("do not face one way"), std::string::npos) << what;
        EXPECT_NE(what.find("between vertices"), std::string::npos) << what;
    }
}

TEST(MeshOrientation, TheInsideOutPhantomIsReadOutward) {
    const test::TempFolder dir;
    const io::ImportedMesh phantom = io::readMesh(test::phantomHead());
    ASSERT_TRUE(phantom.warnings.empty());
    const std::string path = dir.file("phantom-inside-out.ply");
    io::writeMesh(path, insideOut(phantom.mesh), io::MeshFormat::Ply);
    const io::ImportedMesh read = io::readMesh(path);
    EXPECT_EQ(read.warnings.size(), 1u);
    EXPECT_EQ(read.mesh.F, phantom.mesh.F);
    EXPECT_GT(geometry::signedVolume(read.mesh), 0.0);
}

// An open scan facing inward (issue 12): the phantom's face, its back and neck cut away, as a
// photo system might export it with its normals turned in. Its shape says so (size-free flux
// -0.26, against +0.26 facing outward; outward crops at concave sites reach -0.05), so it is turned
// outward with a warning; the outward face and a concave outward crop (the tear trough, 15 mm)
// are read as they are.
TEST(MeshOrientation, AnOpenFaceFacingInwardIsTurnedOutwardAndACropIsLeftAlone) {
    const test::TempFolder dir;
    const io::ImportedMesh phantom = io::readMesh(test::phantomHead());
    const TriMesh& head = phantom.mesh;
    auto keep = [&head](const std::function<bool(const Vec3&)>& inside) {
        TriMesh out;
        out.V = head.V;
        std::vector<Eigen::Index> rows;
        for (Eigen::Index t = 0; t < head.F.rows(); ++t) {
            const Vec3 c = (head.V.row(head.F(t, 0)) + head.V.row(head.F(t, 1)) + head.V.row(head.F(t, 2))) / 3.0;
            if (inside(c)) rows.push_back(t);
        }
        out.F.resize(static_cast<Eigen::Index>(rows.size()), 3);
        for (size_t r = 0; r < rows.size(); ++r) out.F.row(static_cast<Eigen::Index>(r)) = head.F.row(rows[r]);
        return out;
    };
    const Vec3 lo = head.V.colwise().minCoeff(), hi = head.V.colwise().maxCoeff();
    const double zMid = 0.5 * (lo.z() + hi.z()), yNeck = lo.y() + 0.25 * (hi.y() - lo.y());
    const TriMesh face = keep([&](const Vec3& c) { return c.z() > zMid && c.y() > yNeck; });
    ASSERT_GT(face.F.rows(), head.F.rows() / 5);

    const io::ImportedMesh outward = io::readMesh(dir.write("face.ply", test::asciiPly(face)), io::ImportOptions{});
    EXPECT_TRUE(outward.warnings.empty()) << outward.warnings.front();
    EXPECT_EQ(outward.mesh.F, face.F);

    const io::ImportedMesh inward = io::readMesh(dir.write("face-inward.ply", test::asciiPly(insideOut(face))), io::ImportOptions{});
    ASSERT_EQ(inward.warnings.size(), 1u);
    EXPECT_NE(inward.warnings[0].find("open scan faces inward"), std::string::npos) << inward.warnings[0];
    EXPECT_EQ(inward.mesh.F, face.F);

    // The most concave outward crop of that study (tests/broad/open_scan_facing.py): the left tear
    // trough, 15 mm around it (the file's numbers are mm; flux -0.047, and fewer triangles than a
    // scan whose facing is judged): untouched. So is the flat square with a flap of
    // MeshIoRead.ObjWithQuadsNegativeIndicesAndTextureIndices, which reads as inward by its flux.
    const Vec3 tearTrough(21.37, -4.16, 80.32);
    const TriMesh crop = keep([&](const Vec3& c) { return (c - tearTrough).norm() < 15.0; });
    ASSERT_GT(crop.F.rows(), 20);
    const io::ImportedMesh concave = io::readMesh(dir.write("tear-trough.ply", test::asciiPly(crop)), io::ImportOptions{});
    EXPECT_TRUE(concave.warnings.empty()) << concave.warnings.front();
    EXPECT_EQ(concave.mesh.F, crop.F);
}

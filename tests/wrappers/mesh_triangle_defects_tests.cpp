// Degenerate and duplicate triangles (issue 12): reading a mesh says how many there are of each
// kind and names one, in the warnings that go to stderr and the model's metadata; the mesh is read
// as it is (whether they matter depends on where the outline goes: region.h).
#include <gtest/gtest.h>

#include "io_test_helpers.h"
#include "planner/geometry/triangle_defects.h"
#include "planner/io/mesh_io.h"

using namespace planner;

namespace {

// The tetrahedron with triangle 4 = a repeated corner, 5 = no area (its middle corner halfway
// along the edge 0-1; exact in the file's six decimals), 6 = triangle 2 again, facing the other way.
TriMesh tetrahedronWithDefects() {
    TriMesh m = test::floatExactTetrahedron();
    m.V.conservativeResize(5, 3);
    m.V.row(4) = 0.5 * (m.V.row(0) + m.V.row(1));
    m.F.conservativeResize(7, 3);
    m.F.row(4) << 0, 0, 1;
    m.F.row(5) << 0, 4, 1;
    m.F.row(6) << m.F(2, 0), m.F(2, 2), m.F(2, 1);
    return m;
}

bool anyHas(const std::vector<std::string>& texts, const std::string& a, const std::string& b) {
    for (const auto& t : texts)
        if (t.find(a) != std::string::npos && t.find(b) != std::string::npos) return true;
    return false;
}

}  // namespace

TEST(TriangleDefects, EachKindIsCountedWithItsFirstTriangle) {
    const TriMesh m = tetrahedronWithDefects();
    const geometry::TriangleDefects d = geometry::findTriangleDefects(m.V, m.F);
    EXPECT_EQ(d.repeatedCorner, 1);
    EXPECT_EQ(d.firstRepeatedCorner, 4);
    EXPECT_EQ(d.zeroArea, 1);
    EXPECT_EQ(d.firstZeroArea, 5);
    EXPECT_EQ(d.duplicate, 1);
    EXPECT_EQ(d.firstDuplicate, 6);
    EXPECT_EQ(d.duplicateOf, 2);
    const TriMesh clean = test::floatExactTetrahedron();
    const geometry::TriangleDefects none = geometry::findTriangleDefects(clean.V, clean.F);
    EXPECT_EQ(none.repeatedCorner + none.zeroArea + none.duplicate, 0);
}

TEST(TriangleDefects, ReadingAMeshWarnsOfEachKindNamingATriangle) {
    const test::TempFolder dir;
    io::ImportOptions options;
    options.unit = LengthUnit::Decimetre;
    const io::ImportedMesh read = io::readMesh(dir.write("defects.ply", test::asciiPly(tetrahedronWithDefects())), options);
    EXPECT_EQ(read.mesh.F.rows(), 7);  // read as it is
    EXPECT_TRUE(anyHas(read.warnings, "1 degenerate triangle with a corner repeated", "triangle 4")) << read.warnings.size();
    EXPECT_TRUE(anyHas(read.warnings, "1 degenerate triangle of no area", "triangle 5"));
    EXPECT_TRUE(anyHas(read.warnings, "1 duplicate triangle", "triangle 6 repeats triangle 2"));
    for (const auto& w : read.warnings) EXPECT_NE(w.find("defects.ply: "), std::string::npos) << w;
    const io::ImportedMesh clean = io::readMesh(dir.write("clean.ply", test::asciiPly(test::floatExactTetrahedron())), options);
    EXPECT_TRUE(clean.warnings.empty());
}

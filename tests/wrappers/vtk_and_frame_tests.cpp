// .vtk / .vtp through VTK's readers and writers, and the frame 3D Slicer states in a model file
// (SPACE=RAS / SPACE=LPS): a RAS file is read into LPS (the markups' frame) and written back in RAS.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "io_test_helpers.h"
#include "planner/io/mesh_io.h"

using namespace planner;
using planner::test::TempFolder;

namespace {

TriMesh negatedXY(TriMesh m) {
    m.V.col(0) *= -1.0;
    m.V.col(1) *= -1.0;
    return m;
}

std::string asciiStl(const TriMesh& m, const std::string& solidLine) {
    std::string s = solidLine + "\n";
    for (Eigen::Index t = 0; t < m.F.rows(); ++t) {
        s += "facet normal 0 0 0\nouter loop\n";
        for (int k = 0; k < 3; ++k)
            s += "vertex " + std::to_string(m.V(m.F(t, k), 0)) + " " + std::to_string(m.V(m.F(t, k), 1)) + " " +
                 std::to_string(m.V(m.F(t, k), 2)) + "\n";
        s += "endloop\nendfacet\n";
    }
    return s + "endsolid\n";
}

std::string asciiObj(const TriMesh& m, const std::string& comment) {
    std::string s = comment + "\n";
    for (Eigen::Index v = 0; v < m.V.rows(); ++v)
        s += "v " + std::to_string(m.V(v, 0)) + " " + std::to_string(m.V(v, 1)) + " " + std::to_string(m.V(v, 2)) + "\n";
    for (Eigen::Index t = 0; t < m.F.rows(); ++t)
        s += "f " + std::to_string(m.F(t, 0) + 1) + " " + std::to_string(m.F(t, 1) + 1) + " " + std::to_string(m.F(t, 2) + 1) + "\n";
    return s;
}

std::string asciiLegacyVtk(const TriMesh& m, const std::string& header) {
    std::string s = "# vtk DataFile Version 4.2\n" + header + "\nASCII\nDATASET POLYDATA\nPOINTS " +
                    std::to_string(m.V.rows()) + " double\n";
    for (Eigen::Index v = 0; v < m.V.rows(); ++v)
        s += std::to_string(m.V(v, 0)) + " " + std::to_string(m.V(v, 1)) + " " + std::to_string(m.V(v, 2)) + "\n";
    s += "POLYGONS " + std::to_string(m.F.rows()) + " " + std::to_string(4 * m.F.rows()) + "\n";
    for (Eigen::Index t = 0; t < m.F.rows(); ++t)
        s += "3 " + std::to_string(m.F(t, 0)) + " " + std::to_string(m.F(t, 1)) + " " + std::to_string(m.F(t, 2)) + "\n";
    return s;
}

}  // namespace

TEST(VtkFormats, VtkAndVtpKeepEveryBitTheOrderAndAnUnusedVertex) {
    TempFolder dir;
    const TriMesh m = test::awkwardMesh();
    for (const char* name : {"m.vtk", "m.vtp"}) {
        SCOPED_TRACE(name);
        io::writeMesh(dir.file(name), m, io::formatFromPath(name), LengthUnit::Decimetre);
        const io::ImportedMesh back = io::readMesh(dir.file(name));
        EXPECT_EQ(back.format, std::string(name).substr(2));
        ASSERT_EQ(back.mesh.V.rows(), m.V.rows());
        EXPECT_TRUE(back.mesh.V == m.V);
        EXPECT_TRUE(back.mesh.F == m.F);
        EXPECT_EQ(back.frame, "");
    }
    // The unit is stated (legacy header; VTP field data) and read back.
    io::writeMesh(dir.file("mm.vtp"), m, io::MeshFormat::Vtp, LengthUnit::Millimetre);
    io::writeMesh(dir.file("mm.vtk"), m, io::MeshFormat::Vtk, LengthUnit::Millimetre);
    for (const char* name : {"mm.vtp", "mm.vtk"}) {
        const io::ImportedMesh back = io::readMesh(dir.file(name));
        ASSERT_TRUE(back.statedUnit.has_value()) << name;
        EXPECT_EQ(*back.statedUnit, LengthUnit::Millimetre) << name;
    }
}

TEST(VtkFormats, AFileThatIsNoPolygonalModelIsRefusedWithItsName) {
    TempFolder dir;
    const std::string grid = dir.write("grid.vtk", "# vtk DataFile Version 4.2\nx\nASCII\nDATASET STRUCTURED_POINTS\n"
                                                   "DIMENSIONS 2 2 2\nSPACING 1 1 1\nORIGIN 0 0 0\n");
    try {
        io::readMesh(grid);
        FAIL();
    } catch (const io::MeshFileError& e) {
        EXPECT_NE(std::string(e.what()).find("grid.vtk"), std::string::npos) << e.what();
    }
    const std::string garbage = dir.write("garbage.vtp", "<not vtk/>");
    EXPECT_THROW(io::readMesh(garbage), io::MeshFileError);
}

// VTK 9.1's legacy reader trusts a file's counts (one corrupted byte on a POLYGONS line crashed it
// under fuzz_vtk): the geometry is checked first, and every kind of broken section is refused by
// that check, with the file's name; VTK's own binary output (version 4.2, as Slicer writes), a
// version 5.1 file (OFFSETS and CONNECTIVITY) and a file with attribute sections after the
// geometry still read.
TEST(VtkFormats, ABrokenLegacyFileIsRefusedBeforeVtkReadsIt) {
    TempFolder dir;
    const TriMesh m = test::awkwardMesh();
    const std::string good = asciiLegacyVtk(m, "ok");
    auto replaced = [&](const std::string& from, const std::string& to) {
        std::string s = good;
        const auto at = s.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return s.replace(at, from.size(), to);
    };
    const std::string polygons = "POLYGONS " + std::to_string(m.F.rows()) + " " + std::to_string(4 * m.F.rows());
    const std::vector<std::pair<std::string, std::string>> broken = {
        {"size", replaced(polygons, "POLYGONS " + std::to_string(m.F.rows()) + " 7")},
        {"count", replaced(polygons, "POLYGONS 99999999 " + std::to_string(4 * m.F.rows()))},
        {"control", replaced(polygons, "POLYGONS\x01 " + std::to_string(m.F.rows()))},
        {"id", replaced("3 " + std::to_string(m.F(0, 0)) + " ", "3 1000000 ")},
        {"points", replaced("POINTS " + std::to_string(m.V.rows()), "POINTS 4000000000")},
        {"word", replaced("POINTS", "POINTS" + std::string(300, 'x'))},
        {"truncated", good.substr(0, good.size() / 2)},
        // The 5.1 cell layout under a 4.2 header: VTK would read OFFSETS' letters as counts.
        {"layout", replaced(polygons + "\n", "POLYGONS 2 3\nOFFSETS vtktypeint64\n0 3\nCONNECTIVITY vtktypeint64\n0 1 2\n") },
    };
    for (const auto& [what, bytes] : broken) {
        const std::string path = dir.write("broken-" + what + ".vtk", bytes);
        try {
            io::readMesh(path);
            ADD_FAILURE() << what << " was read";
        } catch (const io::MeshFileError& e) {
            EXPECT_NE(std::string(e.what()).find("broken-" + what + ".vtk"), std::string::npos) << e.what();
            const bool checked = std::string(e.what()).find("not a readable VTK polygonal data file") != std::string::npos;
            // A control character ends the geometry: VTK then finds no triangles in what is left.
            EXPECT_TRUE(checked || what == "control") << what << ": " << e.what();
        }
    }
    const std::string withAttributes =
        dir.write("attributes.vtk", good + "POINT_DATA " + std::to_string(m.V.rows()) + "\nSCALARS q float 1\nLOOKUP_TABLE default\n");
    EXPECT_TRUE(io::readMesh(withAttributes).mesh.F == m.F);
    io::writeMesh(dir.file("vtk-own.vtk"), m, io::MeshFormat::Vtk, LengthUnit::Decimetre);  // VTK's writer: 4.2 binary
    EXPECT_TRUE(io::readMesh(dir.file("vtk-own.vtk")).mesh.V == m.V);
    std::string v51 = "# vtk DataFile Version 5.1\nv51\nASCII\nDATASET POLYDATA\nPOINTS " + std::to_string(m.V.rows()) + " double\n";
    for (Eigen::Index v = 0; v < m.V.rows(); ++v)
        v51 += std::to_string(m.V(v, 0)) + " " + std::to_string(m.V(v, 1)) + " " + std::to_string(m.V(v, 2)) + "\n";
    v51 += "POLYGONS " + std::to_string(m.F.rows() + 1) + " " + std::to_string(3 * m.F.rows()) + "\nOFFSETS vtktypeint64\n";
    for (Eigen::Index t = 0; t <= m.F.rows(); ++t) v51 += std::to_string(3 * t) + "\n";
    v51 += "CONNECTIVITY vtktypeint64\n";
    for (Eigen::Index t = 0; t < m.F.rows(); ++t)
        v51 += std::to_string(m.F(t, 0)) + " " + std::to_string(m.F(t, 1)) + " " + std::to_string(m.F(t, 2)) + "\n";
    EXPECT_TRUE(io::readMesh(dir.write("v51.vtk", v51)).mesh.F == m.F);
    std::string badOffsets = v51;
    badOffsets.replace(badOffsets.find("OFFSETS vtktypeint64\n0\n"), 23, "OFFSETS vtktypeint64\n1\n");
    EXPECT_THROW(io::readMesh(dir.write("v51-bad.vtk", badOffsets)), io::MeshFileError);
}

// The headers 3D Slicer writes (vtkMRMLModelStorageNode: "3D Slicer output. SPACE=RAS" in the STL
// and legacy VTK header and the OBJ comment, "SPACE=RAS" as a PLY comment).
TEST(ModelFrame, SlicersRasHeadersAreReadIntoLps) {
    TempFolder dir;
    const TriMesh lps = test::floatExactTetrahedron();
    const TriMesh ras = negatedXY(lps);  // what the file holds
    std::string ply = test::asciiPly(ras);
    ply.insert(ply.find("element vertex"), "comment SPACE=RAS\n");
    const std::string files[] = {
        dir.write("a.stl", asciiStl(ras, "solid 3D Slicer output. SPACE=RAS")),
        dir.write("a.obj", asciiObj(ras, "# 3D Slicer output. SPACE=RAS")),
        dir.write("a.vtk", asciiLegacyVtk(ras, "3D Slicer output. SPACE=RAS")),
        dir.write("a.ply", ply),
    };
    for (const auto& path : files) {
        SCOPED_TRACE(path);
        const io::ImportedMesh m = io::readMesh(path);
        EXPECT_EQ(m.frame, "RAS");
        ASSERT_EQ(m.mesh.F.rows(), 4);
        // Every triangle's corners where the LPS model has them (STL renumbers the vertices).
        for (Eigen::Index t = 0; t < 4; ++t)
            for (int k = 0; k < 3; ++k) {
                const Vec3 p = m.mesh.V.row(m.mesh.F(t, k)).transpose();
                double nearest = 1e9;
                for (Eigen::Index v = 0; v < 4; ++v) nearest = std::min(nearest, (p - Vec3(lps.V.row(v).transpose())).norm());
                EXPECT_LT(nearest, 1e-12);
            }
    }
    // Stated LPS (Slicer's default since 4.11) or nothing: read as it is.
    const io::ImportedMesh stated = io::readMesh(dir.write("l.obj", asciiObj(lps, "# 3D Slicer output. SPACE=LPS")));
    EXPECT_EQ(stated.frame, "LPS");
    EXPECT_TRUE(stated.mesh.V.isApprox(lps.V, 1e-12));
    EXPECT_EQ(io::readMesh(dir.write("n.obj", asciiObj(lps, "# no frame"))).frame, "");
}

TEST(ModelFrame, WrittenInRasEveryFormatReadsBackAsTheSameLpsModel) {
    TempFolder dir;
    const TriMesh m = test::floatExactTetrahedron();
    io::WriteOptions ras;
    ras.frame = "RAS";
    ras.normals = true;
    ras.vertexScalar = {0.0, 1.5, -2.0, 3.25};
    ras.scalarName = "displacement_mm";
    for (const char* name : {"r.ply", "r.stl", "r.obj", "r.vtk", "r.vtp"}) {
        SCOPED_TRACE(name);
        io::writeMesh(dir.file(name), m, io::formatFromPath(name), ras);
        const io::ImportedMesh back = io::readMesh(dir.file(name));
        EXPECT_EQ(back.frame, "RAS");
        ASSERT_EQ(back.mesh.F.rows(), m.F.rows());
        if (std::string(name) != "r.stl") {  // STL renumbers its vertices
            EXPECT_TRUE(back.mesh.V == m.V);
        }
    }
    // The file itself holds RAS: x and y negated.
    std::string untagged = test::readBytes(dir.file("r.obj"));
    untagged.replace(untagged.find("SPACE=RAS"), 9, "SPACE=XXX");
    const io::ImportedMesh raw = io::readMesh(dir.write("raw.obj", untagged));
    EXPECT_EQ(raw.frame, "");
    EXPECT_TRUE(raw.mesh.V == negatedXY(m).V);
    io::WriteOptions unknown;
    unknown.frame = "XYZ";
    EXPECT_THROW(io::writeMesh(dir.file("bad.ply"), m, io::MeshFormat::Ply, unknown), io::MeshFileError);
}

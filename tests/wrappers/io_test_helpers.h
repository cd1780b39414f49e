#pragma once
// Temporary folders and small meshes for the mesh-file tests.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "planner/mesh.h"

namespace planner::test {

// A fresh folder under the system's temp dir, removed with everything in it at the end.
class TempFolder {
public:
    TempFolder() {
        std::string pattern = (std::filesystem::temp_directory_path() / "planner-io-XXXXXX").string();
        if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
        path_ = pattern;
    }
    ~TempFolder() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;

    std::string file(const std::string& name) const { return (path_ / name).string(); }
    std::string write(const std::string& name, const std::string& bytes) const {
        std::ofstream(file(name), std::ios::binary) << bytes;
        return file(name);
    }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

// `m` as an ASCII PLY (six decimals: exact for the float-exact fixtures below).
inline std::string asciiPly(const TriMesh& m) {
    std::string s = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(m.V.rows()) +
                    "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
                    std::to_string(m.F.rows()) + "\nproperty list uchar int vertex_indices\nend_header\n";
    for (Eigen::Index v = 0; v < m.V.rows(); ++v)
        s += std::to_string(m.V(v, 0)) + " " + std::to_string(m.V(v, 1)) + " " + std::to_string(m.V(v, 2)) + "\n";
    for (Eigen::Index t = 0; t < m.F.rows(); ++t)
        s += "3 " + std::to_string(m.F(t, 0)) + " " + std::to_string(m.F(t, 1)) + " " + std::to_string(m.F(t, 2)) + "\n";
    return s;
}

inline std::string readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Outward tetrahedron whose triangles first use the vertices in index order (0, 1, 2, 3), so a
// format that stores triangle soups (STL) reads back in the same numbering. Coordinates are
// exact in float.
inline TriMesh floatExactTetrahedron() {
    TriMesh m;
    m.V.resize(4, 3);
    m.V << 0.5, -1.25, 3.0,   //
        0.5, -0.25, 3.0,      //
        1.5, -1.25, 3.0,      //
        0.5, -1.25, 4.0;
    m.F.resize(4, 3);
    m.F << 0, 1, 2,  //
        0, 3, 1,     //
        0, 2, 3,     //
        1, 3, 2;
    return m;
}

// The same shape with coordinates that no float holds, plus a vertex no triangle uses, listed
// first: readers must keep it and the order.
inline TriMesh awkwardMesh() {
    TriMesh m;
    m.V.resize(5, 3);
    m.V << 7.0, 7.0, 7.0,                                   //
        0.1, 1.0 / 3.0, -2.7e-5,                            //
        0.1, 1.0 / 3.0 + 1.0, -2.7e-5,                      //
        1.1, 1.0 / 3.0, -2.7e-5,                            //
        0.1, 1.0 / 3.0, 1.0 - 2.7e-5 + 12345.678901234567;  //
    m.F.resize(4, 3);
    m.F << 1, 2, 3,  //
        1, 4, 2,     //
        1, 3, 4,     //
        2, 4, 3;
    return m;
}

}  // namespace planner::test

#pragma once
// Temporary folders and small meshes for the mesh-file tests.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "file_bytes.h"
#include "planner/io/mesh_io.h"
#include "planner/mesh.h"
#include "temp_folder.h"

namespace planner::test {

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

// The message readMesh refuses `path` with, or "(it was read)".
inline std::string meshReadError(const std::string& path) {
    try {
        io::readMesh(path);
    } catch (const io::MeshFileError& e) {
        return e.what();
    }
    return "(it was read)";
}

// Standard base64 with padding (glTF's embedded buffers).
inline std::string base64(const std::string& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::uint32_t buffer = 0;
    int bits = 0;
    for (unsigned char c : bytes) {
        buffer = (buffer << 8) | c;
        bits += 8;
        while (bits >= 6) out.push_back(digits[(buffer >> (bits -= 6)) & 63]);
    }
    if (bits > 0) out.push_back(digits[(buffer << (6 - bits)) & 63]);
    while (out.size() % 4) out.push_back('=');
    return out;
}

inline std::string readBytes(const std::string& path) { return fileBytes(path); }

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

#pragma once
// A minimal binary little-endian PLY reader for tests and benchmarks of common/, which must not
// depend on the io wrapper (assimp). Reads the vertex x, y, z (any other vertex properties are
// skipped) and the faces' vertex_indices lists (triangles only). Throws std::runtime_error.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/mesh.h"

namespace planner::test {

inline int plyTypeSize(const std::string& type) {
    if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
    if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" ||
        type == "float32")
        return 4;
    if (type == "double" || type == "float64") return 8;
    throw std::runtime_error("PLY: unknown property type " + type);
}

inline double plyRead(const char* p, const std::string& type) {
    switch (plyTypeSize(type)) {
        case 1: return type[0] == 'u' ? static_cast<double>(*reinterpret_cast<const std::uint8_t*>(p))
                                      : static_cast<double>(*reinterpret_cast<const std::int8_t*>(p));
        case 2: {
            if (type[0] == 'u') { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
            std::int16_t v; std::memcpy(&v, p, 2); return v;
        }
        case 4: {
            if (type == "float" || type == "float32") { float v; std::memcpy(&v, p, 4); return v; }
            if (type[0] == 'u') { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
            std::int32_t v; std::memcpy(&v, p, 4); return v;
        }
        default: { double v; std::memcpy(&v, p, 8); return v; }
    }
}

inline TriMesh readPlyForTests(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot open " + path);
    std::string line;
    long vertexCount = 0, faceCount = 0;
    std::string element;
    std::vector<std::pair<std::string, std::string>> vertexProps;  // name, type
    std::string listCountType, listIndexType;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::istringstream words(line);
        std::string w;
        words >> w;
        if (w == "format" ) { std::string f; words >> f; if (f != "binary_little_endian") throw std::runtime_error(path + ": only binary little-endian PLY"); }
        else if (w == "element") { long n; words >> element >> n; (element == "vertex" ? vertexCount : faceCount) = n; }
        else if (w == "property") {
            std::string type; words >> type;
            if (type == "list") { words >> listCountType >> listIndexType; }
            else if (element == "vertex") { std::string name; words >> name; vertexProps.push_back({name, type}); }
        } else if (w == "end_header") break;
    }
    int stride = 0;
    for (const auto& p : vertexProps) stride += plyTypeSize(p.second);
    TriMesh mesh;
    mesh.V.resize(vertexCount, 3);
    std::vector<char> buffer(static_cast<size_t>(stride));
    for (long v = 0; v < vertexCount; ++v) {
        in.read(buffer.data(), stride);
        int offset = 0;
        for (const auto& p : vertexProps) {
            const double value = plyRead(buffer.data() + offset, p.second);
            if (p.first == "x") mesh.V(v, 0) = value;
            if (p.first == "y") mesh.V(v, 1) = value;
            if (p.first == "z") mesh.V(v, 2) = value;
            offset += plyTypeSize(p.second);
        }
    }
    mesh.F.resize(faceCount, 3);
    const int countSize = plyTypeSize(listCountType), indexSize = plyTypeSize(listIndexType);
    char tmp[8];
    for (long f = 0; f < faceCount; ++f) {
        in.read(tmp, countSize);
        const int n = static_cast<int>(plyRead(tmp, listCountType));
        if (n != 3) throw std::runtime_error(path + ": a face is not a triangle");
        for (int k = 0; k < 3; ++k) {
            in.read(tmp, indexSize);
            mesh.F(f, k) = static_cast<int>(plyRead(tmp, listIndexType));
        }
    }
    if (!in) throw std::runtime_error(path + ": truncated file");
    return mesh;
}

}  // namespace planner::test

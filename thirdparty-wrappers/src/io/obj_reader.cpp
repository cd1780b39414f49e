// OBJ is read here rather than by assimp: assimp gives every face corner its own vertex, so the
// file's shared vertices, their order and their count would be lost (welding afterwards restores
// sharing but not the order). Only geometry is read: v and f (vt/vn/groups/materials ignored;
// p and l lines carry no triangles). Polygons become fans, exact for the convex faces OBJ holds
// in practice.
#include <charconv>
#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include "mesh_io_detail.h"

namespace planner::io::detail {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::string_view nextToken(std::string_view& line) {
    std::size_t start = 0;
    while (start < line.size() && isBlank(line[start])) ++start;
    std::size_t end = start;
    while (end < line.size() && !isBlank(line[end])) ++end;
    std::string_view token = line.substr(start, end - start);
    line.remove_prefix(end);
    return token;
}

}  // namespace

ParsedMesh readObj(const std::string& name, const std::string& bytes) {
    ParsedMesh parsed;
    parsed.format = "obj";
    std::vector<double> coordinates;
    std::vector<std::int64_t> triangles;  // 0-based; checked against the vertex count at the end
    std::vector<std::int64_t> polygon;

    std::size_t pos = 0;
    std::size_t lineNumber = 0;
    while (pos < bytes.size()) {
        std::size_t eol = bytes.find('\n', pos);
        if (eol == std::string::npos) eol = bytes.size();
        std::string_view line(bytes.data() + pos, eol - pos);
        pos = eol + 1;
        ++lineNumber;
        const std::string where = "line " + std::to_string(lineNumber) + ": ";

        std::string_view keyword = nextToken(line);
        // A vertex or face line cut short still parses ("f 10 11 12" cut to "f 10 11 1"): the
        // missing line break at the end of the file is what shows it.
        if (eol == bytes.size() && (keyword == "v" || keyword == "f"))
            throw MeshFileError(name + ": " + where + "the last line does not end with a line break (truncated file?)");
        if (keyword == "v") {
            for (int a = 0; a < 3; ++a) {
                std::string_view token = nextToken(line);
                double value = 0.0;
                auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
                if (token.empty() || ec != std::errc() || end != token.data() + token.size())
                    throw MeshFileError(name + ": " + where + "vertex " +
                                        std::to_string(coordinates.size() / 3) +
                                        " needs three numeric coordinates");
                coordinates.push_back(value);
            }
        } else if (keyword == "f") {
            polygon.clear();
            const auto vertexCount = static_cast<std::int64_t>(coordinates.size() / 3);
            for (std::string_view token = nextToken(line); !token.empty(); token = nextToken(line)) {
                const std::string_view index = token.substr(0, token.find('/'));
                std::int64_t value = 0;
                auto [end, ec] = std::from_chars(index.data(), index.data() + index.size(), value);
                if (index.empty() || ec != std::errc() || end != index.data() + index.size() || value == 0)
                    throw MeshFileError(name + ": " + where + "'" + std::string(token) +
                                        "' is not a vertex index (OBJ counts from 1)");
                // Negative indices count back from the last vertex defined so far.
                const std::int64_t zeroBased = value > 0 ? value - 1 : vertexCount + value;
                if (zeroBased < 0)
                    throw MeshFileError(name + ": " + where + "index " + std::to_string(value) +
                                        " reaches before the first vertex");
                polygon.push_back(zeroBased);
            }
            if (polygon.size() < 3) continue;  // a degenerate face: nothing to draw
            for (std::size_t k = 2; k < polygon.size(); ++k)
                triangles.insert(triangles.end(), {polygon[0], polygon[k - 1], polygon[k]});
        } else if (keyword == "#") {
            std::string_view word = nextToken(line);
            if (word == "unit:" || word == "unit" || word == "units:")
                if (auto unit = unitFromStatement(std::string(nextToken(line)))) parsed.statedUnit = unit;
        }
    }

    const std::size_t vertexCount = coordinates.size() / 3;
    if (vertexCount == 0 && triangles.empty())
        throw MeshFileError(name + ": not an OBJ mesh (no vertex or face lines)");
    if (triangles.empty())
        throw MeshFileError(name + ": has no triangles (points or lines only)");
    if (vertexCount > static_cast<std::size_t>(std::numeric_limits<int>::max()) ||
        triangles.size() / 3 > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        throw MeshFileError(name + ": too many vertices or faces");

    parsed.mesh.V = Eigen::Map<const Vertices>(coordinates.data(),
                                               static_cast<Eigen::Index>(vertexCount), 3);
    parsed.mesh.F.resize(static_cast<Eigen::Index>(triangles.size() / 3), 3);
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        if (triangles[i] >= static_cast<std::int64_t>(vertexCount))
            throw MeshFileError(name + ": face " + std::to_string(i / 3) + " refers to vertex " +
                                std::to_string(triangles[i] + 1) + ", but the file has only " +
                                std::to_string(vertexCount) + " vertices");
        parsed.mesh.F(static_cast<Eigen::Index>(i / 3), static_cast<Eigen::Index>(i % 3)) =
            static_cast<int>(triangles[i]);
    }
    return parsed;
}

}  // namespace planner::io::detail

// OBJ is read here rather than by assimp: assimp gives every face corner its own vertex, so the
// file's shared vertices, their order and their count would be lost (welding afterwards restores
// sharing but not the order). Read: v (with the common "v x y z r g b" colour extension), vt and
// f (vn, groups ignored; p and l lines carry no triangles), and the texture image: the map_Kd of
// the first material of the first mtllib. Texture coordinates are kept per vertex (the corner's
// vt of a vertex's first use): a vertex on a texture seam keeps one of its two. Polygons become
// fans, exact for the convex faces OBJ holds in practice.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string_view>
#include <vector>

#include "mesh_io_detail.h"
#include "planner/read_file.h"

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

bool parseDouble(std::string_view token, double& value) {
    auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    return !token.empty() && ec == std::errc() && end == token.data() + token.size();
}

// The image the OBJ's material names, as a path from the OBJ's folder; "" when there is none
// or the material file cannot be read (a warning says so: the geometry is still good).
std::string objTextureImage(const std::string& name, const std::string& mtllib, std::vector<std::string>& warnings) {
    if (mtllib.empty()) return {};
    const std::filesystem::path mtl = std::filesystem::path(name).parent_path() / mtllib;
    try {
        const std::string image = mtlDiffuseMap(readRegularFile(mtl.string(), kMaxMeshFileBytes, "material file"));
        return image.empty() ? std::string() : (mtl.parent_path() / image).string();
    } catch (const FileReadError& e) {
        warnings.push_back(name + ": its material file is not read (" + e.what() + "): no texture");
        return {};
    }
}

}  // namespace

std::string mtlDiffuseMap(const std::string& text) {
    std::size_t pos = 0;
    int materials = 0;
    while (pos < text.size()) {
        std::size_t eol = text.find('\n', pos);
        if (eol == std::string::npos) eol = text.size();
        std::string_view line(text.data() + pos, eol - pos);
        pos = eol + 1;
        const std::string_view keyword = nextToken(line);
        if (keyword == "newmtl" && ++materials > 1) break;
        if (keyword != "map_Kd") continue;
        // Options ("-s 1 1 1", "-bm 0.5") come before the file name, which is the rest of the line.
        std::string_view rest = line;
        while (!rest.empty() && isBlank(rest.front())) rest.remove_prefix(1);
        while (!rest.empty() && isBlank(rest.back())) rest.remove_suffix(1);
        while (!rest.empty() && rest.front() == '-') {
            const std::string_view option = nextToken(rest);
            const int args = option == "-o" || option == "-s" || option == "-t" ? 3 : (option == "-mm" ? 2 : 1);
            for (int k = 0; k < args; ++k) nextToken(rest);
            while (!rest.empty() && isBlank(rest.front())) rest.remove_prefix(1);
        }
        return std::string(rest);
    }
    return {};
}

ParsedMesh readObj(const std::string& name, const std::string& bytes) {
    ParsedMesh parsed;
    parsed.format = "obj";
    std::vector<double> coordinates;
    std::vector<std::int64_t> triangles;  // 0-based; checked against the vertex count at the end
    std::vector<std::int64_t> polygon;
    std::vector<std::int64_t> polygonUv;
    std::vector<double> colours;   // 3 per vertex when every v line has them
    bool allColoured = true;
    std::vector<double> uvs;       // the vt lines, 2 each
    std::vector<std::int64_t> vertexUv;  // per vertex: its vt (0-based), -1 until a corner names one
    std::size_t seamVertices = 0;
    std::string mtllib;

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
            double rgb[3];
            bool coloured = true;
            for (double& c : rgb) coloured = coloured && parseDouble(nextToken(line), c);
            allColoured = allColoured && coloured;
            if (allColoured) colours.insert(colours.end(), rgb, rgb + 3);
        } else if (keyword == "vt") {
            double u = 0, v = 0;
            if (!parseDouble(nextToken(line), u)) u = std::nan("");
            if (!parseDouble(nextToken(line), v)) v = 0.0;  // "vt u" is allowed: v defaults to 0
            uvs.insert(uvs.end(), {u, v});
        } else if (keyword == "mtllib") {
            if (mtllib.empty()) {
                while (!line.empty() && isBlank(line.front())) line.remove_prefix(1);
                while (!line.empty() && isBlank(line.back())) line.remove_suffix(1);
                mtllib = std::string(line);
            }
        } else if (keyword == "f") {
            polygon.clear();
            polygonUv.clear();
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
                const std::size_t slash = token.find('/');
                std::int64_t uv = 0;
                if (slash != std::string_view::npos) {
                    std::string_view uvText = token.substr(slash + 1);
                    uvText = uvText.substr(0, uvText.find('/'));
                    auto [uvEnd, uvEc] = std::from_chars(uvText.data(), uvText.data() + uvText.size(), uv);
                    if (uvEc != std::errc() || uvEnd != uvText.data() + uvText.size()) uv = 0;
                }
                const auto uvCount = static_cast<std::int64_t>(uvs.size() / 2);
                // An index past the texture coordinates read so far (or before the first) names none.
                const std::int64_t uvAt = uv > 0 ? uv - 1 : (uv < 0 ? uvCount + uv : -1);
                polygonUv.push_back(uvAt >= 0 && uvAt < uvCount ? uvAt : -1);
            }
            if (vertexUv.size() < coordinates.size() / 3) vertexUv.resize(coordinates.size() / 3, -1);
            for (std::size_t k = 0; k < polygon.size(); ++k) {
                const std::int64_t uv = polygonUv[k];
                if (uv < 0 || polygon[k] >= static_cast<std::int64_t>(vertexUv.size())) continue;
                std::int64_t& mine = vertexUv[static_cast<std::size_t>(polygon[k])];
                if (mine < 0) mine = uv;
                else if (mine != uv && uv * 2 + 1 < static_cast<std::int64_t>(uvs.size()) &&
                         (uvs[static_cast<std::size_t>(mine * 2)] != uvs[static_cast<std::size_t>(uv * 2)] ||
                          uvs[static_cast<std::size_t>(mine * 2 + 1)] != uvs[static_cast<std::size_t>(uv * 2 + 1)]))
                    ++seamVertices;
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
    const auto n = static_cast<Eigen::Index>(vertexCount);
    if (allColoured && colours.size() == 3 * vertexCount) {
        // Floats 0..1 as most writers put them; a file with any value above 1 is taken as 0..255.
        const double top = *std::max_element(colours.begin(), colours.end());
        const double factor = top > 1.0 ? 1.0 : 255.0;
        parsed.attributes.colours.setConstant(n, 4, 255);
        for (Eigen::Index v = 0; v < n; ++v)
            for (int c = 0; c < 3; ++c)
                parsed.attributes.colours(v, c) = static_cast<unsigned char>(
                    std::clamp(std::round(colours[static_cast<std::size_t>(3 * v + c)] * factor), 0.0, 255.0));
    }
    vertexUv.resize(vertexCount, -1);
    const bool anyUv = std::any_of(vertexUv.begin(), vertexUv.end(), [](std::int64_t k) { return k >= 0; });
    if (anyUv) {
        parsed.attributes.uv.setZero(n, 2);
        for (Eigen::Index v = 0; v < n; ++v) {
            const std::int64_t k = vertexUv[static_cast<std::size_t>(v)];
            if (k < 0 || 2 * k + 1 >= static_cast<std::int64_t>(uvs.size())) continue;
            parsed.attributes.uv(v, 0) = uvs[static_cast<std::size_t>(2 * k)];
            parsed.attributes.uv(v, 1) = uvs[static_cast<std::size_t>(2 * k + 1)];
        }
        if (!parsed.attributes.uv.allFinite()) parsed.attributes.uv.resize(0, 2);
        if (seamVertices > 0)
            parsed.warnings.push_back(name + ": " + std::to_string(seamVertices) + " vertices have two texture coordinates "
                                      "(a texture seam); each keeps its first, so the texture may smear along the seam");
        parsed.attributes.textureImage = objTextureImage(name, mtllib, parsed.warnings);
    }
    return parsed;
}

}  // namespace planner::io::detail

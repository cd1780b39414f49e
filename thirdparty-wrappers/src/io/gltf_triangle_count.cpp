// assimp's glTF 2 importer skips a triangle with an index past the vertex count without a word
// (the mesh simply has one triangle less). The file's own JSON says how many there are, so the
// reader can tell when some went missing.
#include <cstdint>
#include <cstring>

#include "mesh_io_detail.h"
#include "planner/json.h"

namespace planner::io::detail {
namespace {

// The JSON of a .gltf file, or of a .glb file's first chunk; discarded when neither.
Json gltfJson(const std::string& bytes) {
    if (bytes.size() >= 20 && bytes.compare(0, 4, "glTF") == 0) {
        std::uint32_t chunkLength = 0, chunkType = 0;
        std::memcpy(&chunkLength, bytes.data() + 12, 4);
        std::memcpy(&chunkType, bytes.data() + 16, 4);
        if (chunkType != 0x4E4F534Au || chunkLength > bytes.size() - 20) return Json::value_t::discarded;
        return Json::parse(bytes.begin() + 20, bytes.begin() + 20 + chunkLength, nullptr, false);
    }
    return Json::parse(bytes, nullptr, false);
}

}  // namespace

std::optional<std::uint64_t> gltfTriangleCount(const std::string& bytes) {
    const Json doc = gltfJson(bytes);
    if (!doc.is_object() || !doc.contains("meshes") || !doc["meshes"].is_array()) return std::nullopt;
    const Json accessors = doc.value("accessors", Json::array());
    auto accessorCount = [&](const Json& index) -> std::optional<std::uint64_t> {
        if (!index.is_number_unsigned() || !accessors.is_array() || index.get<std::uint64_t>() >= accessors.size())
            return std::nullopt;
        const Json& accessor = accessors[index.get<std::size_t>()];
        if (!accessor.is_object() || !accessor.contains("count") || !accessor["count"].is_number_unsigned())
            return std::nullopt;
        return accessor["count"].get<std::uint64_t>();
    };
    std::uint64_t triangles = 0;
    for (const Json& mesh : doc["meshes"]) {
        if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) return std::nullopt;
        for (const Json& primitive : mesh["primitives"]) {
            if (!primitive.is_object()) return std::nullopt;
            const Json mode = primitive.value("mode", Json(4));
            if (!mode.is_number_unsigned()) return std::nullopt;
            std::optional<std::uint64_t> count;
            if (primitive.contains("indices")) count = accessorCount(primitive["indices"]);
            else if (primitive.contains("attributes") && primitive["attributes"].is_object() &&
                     primitive["attributes"].contains("POSITION"))
                count = accessorCount(primitive["attributes"]["POSITION"]);
            if (!count) return std::nullopt;
            switch (mode.get<unsigned>()) {
                case 4: triangles += *count / 3; break;                    // TRIANGLES
                case 5: case 6: triangles += *count > 2 ? *count - 2 : 0; break;  // STRIP, FAN
                default: break;                                            // points and lines
            }
        }
    }
    return triangles;
}

}  // namespace planner::io::detail

// Every format but PLY and OBJ (read by hand for exactness) goes through assimp: STL, glTF/GLB,
// FBX, DAE, 3DS, OFF, ... All meshes of the scene are joined into one, each instance placed by
// its node's accumulated transform, so the result looks as the file's scene does.
#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "mesh_io_detail.h"
#include "planner/read_file.h"

namespace planner::io::detail {
namespace {

// The files assimp opens itself (a glTF's .bin buffers, an OBJ's .mtl) pass the same check as
// the mesh file: a regular file within the size limit, never a FIFO or a device.
class RegularFilesOnly : public Assimp::DefaultIOSystem {
public:
    bool Exists(const char* file) const override {
        try {
            checkRegularFile(file, kMaxMeshFileBytes, "mesh file");
            return true;
        } catch (const FileReadError&) {
            return false;
        }
    }
    Assimp::IOStream* Open(const char* file, const char* mode) override {
        if (!Exists(file)) return nullptr;
        return Assimp::DefaultIOSystem::Open(file, mode);
    }
};

struct Gather {
    bool cornersAreTriangles = false;  // STL: vertex 3t+c is corner c of triangle t
    std::vector<double> coordinates;
    std::vector<int> triangles;
    std::size_t skippedNonTriangles = 0;
    // Per vertex, for the meshes that have them (white and (0, 0) for those that do not).
    std::vector<unsigned char> colours;  // RGBA
    std::vector<double> uv;
    bool anyColour = false;
    bool anyUv = false;
    std::string texture;  // the first diffuse / base-colour texture file a textured mesh names
};

unsigned char colourByte(float value) {
    return static_cast<unsigned char>(std::clamp(std::round(double(value) * 255.0), 0.0, 255.0));
}

void gatherAttributes(const aiScene& scene, const aiMesh& mesh, Gather& out) {
    const bool colour = mesh.HasVertexColors(0);
    const bool uv = mesh.HasTextureCoords(0);
    out.anyColour = out.anyColour || colour;
    out.anyUv = out.anyUv || uv;
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
        if (colour) {
            const aiColor4D& c = mesh.mColors[0][v];
            out.colours.insert(out.colours.end(), {colourByte(c.r), colourByte(c.g), colourByte(c.b), colourByte(c.a)});
        } else {
            out.colours.insert(out.colours.end(), {255, 255, 255, 255});
        }
        out.uv.insert(out.uv.end(), {uv ? double(mesh.mTextureCoords[0][v].x) : 0.0, uv ? double(mesh.mTextureCoords[0][v].y) : 0.0});
    }
    if (!uv || !out.texture.empty() || mesh.mMaterialIndex >= scene.mNumMaterials) return;
    const aiMaterial& material = *scene.mMaterials[mesh.mMaterialIndex];
    aiString file;
    for (aiTextureType type : {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE})
        if (material.GetTexture(type, 0, &file) == AI_SUCCESS && file.length > 0 && file.data[0] != '*') {  // "*0": embedded
            out.texture = file.C_Str();
            return;
        }
}

void gatherNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, Gather& out) {
    const aiMatrix4x4 transform = parent * node.mTransformation;
    // A mirroring transform turns counter-clockwise triangles clockwise; undo that.
    const bool mirrored = transform.Determinant() < 0;
    const bool identity = transform.IsIdentity();
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
        const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
        const auto offset = static_cast<std::int64_t>(out.coordinates.size() / 3);
        if (offset + mesh.mNumVertices > std::numeric_limits<int>::max())
            throw MeshFileError("too many vertices");
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D& raw = mesh.mVertices[v];
            // Checked before the transform, which would smear one NaN over all three axes.
            if (!std::isfinite(raw.x) || !std::isfinite(raw.y) || !std::isfinite(raw.z)) {
                const auto index = offset + v;
                const std::string where = out.cornersAreTriangles
                    ? "triangle " + std::to_string(index / 3) + " corner " + std::to_string(index % 3)
                    : "vertex " + std::to_string(index);
                const bool nan = std::isnan(raw.x) || std::isnan(raw.y) || std::isnan(raw.z);
                throw MeshFileError(where + " has " + (nan ? "a NaN" : "an infinite") + " coordinate (" +
                                    formatExact(raw.x) + ", " + formatExact(raw.y) + ", " +
                                    formatExact(raw.z) + ")");
            }
            const aiVector3D p = identity ? raw : transform * raw;
            out.coordinates.insert(out.coordinates.end(), {double(p.x), double(p.y), double(p.z)});
        }
        if (!out.cornersAreTriangles) gatherAttributes(scene, mesh, out);
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3) {
                ++out.skippedNonTriangles;  // points and lines
                continue;
            }
            const int a = static_cast<int>(offset + face.mIndices[0]);
            const int b = static_cast<int>(offset + face.mIndices[1]);
            const int c = static_cast<int>(offset + face.mIndices[2]);
            if (mirrored) out.triangles.insert(out.triangles.end(), {a, c, b});
            else out.triangles.insert(out.triangles.end(), {a, b, c});
        }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) gatherNode(scene, *node.mChildren[c], transform, out);
}

}  // namespace

ParsedMesh readWithAssimp(const std::string& path, const std::string& extension, const std::string& bytes) {
    Assimp::Importer importer;
    importer.SetIOHandler(new RegularFilesOnly);  // the importer owns it
    // Triangulate polygons; validate indices. No JoinIdenticalVertices, no cache optimisation:
    // they would renumber vertices the file shares already (glTF); STL is welded afterwards.
    const unsigned flags = aiProcess_Triangulate | aiProcess_ValidateDataStructure;
    const aiScene* scene = importer.ReadFile(path, flags);
    if (!scene) {
        const char* why = importer.GetErrorString();
        throw MeshFileError(path + ": cannot be read as a mesh (" +
                            (why && *why ? std::string(why) : std::string("unknown format")) + ")");
    }
    if (!scene->mRootNode || scene->mNumMeshes == 0)
        throw MeshFileError(path + ": holds no mesh (not a mesh file?)");

    const bool isStl = extension == "stl" || extension == "stla" || extension == "stlb";
    Gather gathered;
    gathered.cornersAreTriangles = isStl;
    try {
        gatherNode(*scene, *scene->mRootNode, aiMatrix4x4(), gathered);
    } catch (const MeshFileError& e) {
        throw MeshFileError(path + ": " + e.what());
    }
    if (gathered.triangles.empty()) throw MeshFileError(path + ": has no triangles (points or lines only)");
    if (extension == "gltf" || extension == "glb") {
        std::uint64_t read = 0;
        for (unsigned m = 0; m < scene->mNumMeshes; ++m)
            for (unsigned f = 0; f < scene->mMeshes[m]->mNumFaces; ++f) read += scene->mMeshes[m]->mFaces[f].mNumIndices == 3;
        const std::optional<std::uint64_t> declared = gltfTriangleCount(bytes);
        if (declared && read < *declared)
            throw MeshFileError(path + ": declares " + std::to_string(*declared) + " triangles but only " +
                                std::to_string(read) + " could be read (" + std::to_string(*declared - read) +
                                " dropped: a vertex index past the end of its vertices?)");
    }

    ParsedMesh parsed;
    parsed.format = extension == "glb" ? "gltf" : (extension.empty() ? "unknown" : extension);
    parsed.mesh.V = Eigen::Map<const Vertices>(gathered.coordinates.data(),
                                               static_cast<Eigen::Index>(gathered.coordinates.size() / 3), 3);
    parsed.mesh.F = Eigen::Map<const Triangles>(gathered.triangles.data(),
                                                static_cast<Eigen::Index>(gathered.triangles.size() / 3), 3);

    if (isStl) {
        parsed.format = "stl";
        parsed.mesh = weldIdenticalVertices(parsed.mesh);
    } else {
        const auto n = parsed.mesh.V.rows();
        if (gathered.anyColour)
            parsed.attributes.colours = Eigen::Map<const Eigen::Matrix<unsigned char, Eigen::Dynamic, 4, Eigen::RowMajor>>(
                gathered.colours.data(), n, 4);
        if (gathered.anyUv) {
            parsed.attributes.uv = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>>(gathered.uv.data(), n, 2);
            parsed.attributes.textureImage = gathered.texture;
        }
    }
    return parsed;
}

}  // namespace planner::io::detail

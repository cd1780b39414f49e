#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>

#include "mesh_io_detail.h"
#include "planner/io/provenance.h"
#include "planner/read_file.h"

namespace planner::io {
namespace {

std::string readWholeFile(const std::string& path) {
    try {
        return readRegularFile(path, kMaxMeshFileBytes, "mesh file");
    } catch (const FileReadError& e) {
        throw MeshFileError(e.what());
    }
}

bool startsWithPlyMagic(const std::string& bytes) {
    return bytes.size() >= 4 && bytes.compare(0, 3, "ply") == 0 && (bytes[3] == '\n' || bytes[3] == '\r');
}

// assimp says only "Failed to determine STL storage representation" for a cut binary STL.
void checkBinaryStlSize(const std::string& path, const std::string& bytes) {
    if (bytes.compare(0, 5, "solid") == 0) return;  // ASCII (or a binary one assimp sorts out)
    if (bytes.size() < 84)
        throw MeshFileError(path + ": too short for a binary STL header (" + std::to_string(bytes.size()) +
                            " bytes; truncated file?)");
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    if constexpr (__BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__) count = __builtin_bswap32(count);
    const std::uint64_t needed = 84 + 50ull * count;
    if (bytes.size() < needed)
        throw MeshFileError(path + ": binary STL announces " + std::to_string(count) + " triangles (" +
                            std::to_string(needed) + " bytes) but the file has " +
                            std::to_string(bytes.size()) + " bytes (truncated file)");
}

// Our binary STL header says "... unit: mm"; other writers' headers may say anything.
std::optional<LengthUnit> stlHeaderUnit(const std::string& bytes) {
    const std::string header = bytes.substr(0, std::min<std::size_t>(80, bytes.size()));
    const auto at = header.find("unit: ");
    if (at == std::string::npos) return std::nullopt;
    return detail::unitFromStatement(header.substr(at + 6));
}

}  // namespace

ImportedMesh readMesh(const std::string& path, const ImportOptions& options) {
    if (!std::isfinite(options.scale) || options.scale <= 0)
        throw MeshFileError(path + ": the import scale must be a positive number, not " +
                            detail::formatExact(options.scale));
    const std::string bytes = readWholeFile(path);
    if (bytes.empty()) throw MeshFileError(path + ": the file is empty");

    const std::string extension = detail::lowerExtension(path);
    detail::ParsedMesh parsed;
    if (startsWithPlyMagic(bytes)) {
        parsed = detail::readPly(path, bytes);
    } else if (extension == "ply") {
        throw MeshFileError(path + ": not a PLY file (it does not start with 'ply')");
    } else if (extension == "obj") {
        parsed = detail::readObj(path, bytes);
    } else if (extension == "vtk" || extension == "vtp") {
        parsed = detail::readVtk(path, bytes, extension == "vtp");
    } else {
        if (extension == "stl") checkBinaryStlSize(path, bytes);
        if (extension == "off") detail::checkOffHeader(path, bytes);
        parsed = detail::readWithAssimp(path, extension, bytes);
        if (parsed.format == "stl") parsed.statedUnit = stlHeaderUnit(bytes);
    }
    if (parsed.frame.empty()) parsed.frame = detail::statedFrame(bytes, parsed.format);
    if (parsed.frame == "RAS") {
        // Into LPS, the frame markups are read in: x and y change sign, a rotation by 180 degrees
        // about z, so the triangles keep their facing.
        parsed.mesh.V.col(0) *= -1.0;
        parsed.mesh.V.col(1) *= -1.0;
    }
    detail::validateMesh(path, parsed.mesh);
    detail::orientOutward(path, parsed.mesh, parsed.warnings);
    detail::warnOfTriangleDefects(path, parsed.mesh, parsed.warnings);

    ImportedMesh imported;
    imported.format = parsed.format;
    imported.statedUnit = parsed.statedUnit;
    imported.frame = parsed.frame;
    imported.warnings = parsed.warnings;
    imported.sha256 = sha256Hex(bytes.data(), bytes.size());
    imported.attributes = std::move(parsed.attributes);
    VertexAttributes& a = imported.attributes;
    const Eigen::Index n = parsed.mesh.V.rows();
    if (a.colours.rows() != 0 && a.colours.rows() != n) a.colours.resize(0, 4);  // never one of another size
    if (a.uv.rows() != 0 && a.uv.rows() != n) a.uv.resize(0, 2);
    if (a.uv.rows() == 0) a.textureImage.clear();
    if (!a.textureImage.empty()) {
        // Relative to the model file, as every format means it; absolute from here on.
        std::error_code ec;
        const std::filesystem::path image = std::filesystem::path(path).parent_path() / a.textureImage;
        a.textureImage = std::filesystem::absolute(image, ec).lexically_normal().string();
        if (ec || !std::filesystem::is_regular_file(a.textureImage, ec))
            imported.warnings.push_back(path + ": its texture image " + image.string() + " is not there");
    }
    const LengthUnit unit = options.useStatedUnit && parsed.statedUnit ? *parsed.statedUnit : options.unit;
    imported.toDecimetres = lengthFactor(unit, LengthUnit::Decimetre) * options.scale;
    imported.mesh = std::move(parsed.mesh);
    // Skipping the identity keeps decimetre files bit-exact.
    if (imported.toDecimetres != 1.0) imported.mesh.V *= imported.toDecimetres;
    return imported;
}

}  // namespace planner::io

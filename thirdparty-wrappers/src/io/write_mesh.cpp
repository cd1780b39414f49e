#include <cmath>

#include "mesh_io_detail.h"
#include "planner/files/write_file_atomically.h"

namespace planner::io {

MeshFormat formatFromPath(const std::string& path) {
    const std::string extension = detail::lowerExtension(path);
    if (extension == "ply") return MeshFormat::Ply;
    if (extension == "stl") return MeshFormat::Stl;
    if (extension == "obj") return MeshFormat::Obj;
    throw MeshFileError(path + ": cannot tell the mesh format from the name (use .ply, .stl or .obj)");
}

void writeMesh(const std::string& path, const TriMesh& mesh, MeshFormat format, LengthUnit unit,
               double scale) {
    if (!std::isfinite(scale) || scale <= 0)
        throw MeshFileError(path + ": the export scale must be a positive number, not " +
                            detail::formatExact(scale));
    if (mesh.F.rows() == 0) throw MeshFileError(path + ": nothing to write, the mesh has no triangles");
    detail::validateMesh(path + " (mesh to write)", mesh);

    // file x (unit in dm) x scale = decimetres, the inverse of readMesh.
    const double fromDecimetres = 1.0 / (lengthFactor(unit, LengthUnit::Decimetre) * scale);
    TriMesh inFileUnits = mesh;
    if (fromDecimetres != 1.0) inFileUnits.V *= fromDecimetres;

    std::string bytes;
    switch (format) {
        case MeshFormat::Ply: bytes = detail::encodePly(inFileUnits, unit, scale); break;
        case MeshFormat::Stl: bytes = detail::encodeStl(path, inFileUnits, unit, scale); break;
        case MeshFormat::Obj: bytes = detail::encodeObj(inFileUnits, unit, scale); break;
    }
    try {
        files::writeFileAtomically(path, bytes);  // never half a mesh over the old one
    } catch (const files::FileWriteError& e) {
        throw MeshFileError(e.what());
    }
}

}  // namespace planner::io

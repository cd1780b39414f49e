#include <cmath>

#include "mesh_io_detail.h"
#include "planner/files/write_file_atomically.h"

namespace planner::io {

std::optional<MeshFormat> formatFromName(const std::string& name) {
    if (name == "ply") return MeshFormat::Ply;
    if (name == "stl") return MeshFormat::Stl;
    if (name == "obj") return MeshFormat::Obj;
    if (name == "vtk") return MeshFormat::Vtk;
    if (name == "vtp") return MeshFormat::Vtp;
    return std::nullopt;
}

const char* formatName(MeshFormat format) {
    switch (format) {
        case MeshFormat::Ply: return "ply";
        case MeshFormat::Stl: return "stl";
        case MeshFormat::Obj: return "obj";
        case MeshFormat::Vtk: return "vtk";
        case MeshFormat::Vtp: return "vtp";
    }
    return "ply";
}

MeshFormat formatFromPath(const std::string& path) {
    if (auto format = formatFromName(detail::lowerExtension(path))) return *format;
    throw MeshFileError(path + ": cannot tell the mesh format from the name (use .ply, .stl, .obj, .vtk or .vtp)");
}

void writeMesh(const std::string& path, const TriMesh& mesh, MeshFormat format, LengthUnit unit, double scale) {
    WriteOptions options;
    options.unit = unit;
    options.scale = scale;
    writeMesh(path, mesh, format, options);
}

void writeMesh(const std::string& path, const TriMesh& mesh, MeshFormat format, const WriteOptions& o) {
    if (!std::isfinite(o.scale) || o.scale <= 0)
        throw MeshFileError(path + ": the export scale must be a positive number, not " + detail::formatExact(o.scale));
    if (mesh.F.rows() == 0) throw MeshFileError(path + ": nothing to write, the mesh has no triangles");
    if (o.frame != "" && o.frame != "RAS" && o.frame != "LPS")
        throw MeshFileError(path + ": the frame must be RAS, LPS or none, not \"" + o.frame + "\"");
    if (!o.vertexScalar.empty() && o.vertexScalar.size() != static_cast<std::size_t>(mesh.V.rows()))
        throw MeshFileError(path + ": " + std::to_string(o.vertexScalar.size()) + " scalar values for " +
                            std::to_string(mesh.V.rows()) + " vertices");
    detail::validateMesh(path + " (mesh to write)", mesh);

    // file x (unit in dm) x scale = decimetres, the inverse of readMesh.
    const double fromDecimetres = 1.0 / (lengthFactor(o.unit, LengthUnit::Decimetre) * o.scale);
    TriMesh inFileUnits = mesh;
    if (fromDecimetres != 1.0) inFileUnits.V *= fromDecimetres;
    Eigen::MatrixXd normals;
    if (o.normals) normals = detail::vertexNormalsOf(mesh);
    if (o.frame == "RAS") {  // LPS -> RAS: x and y change sign (a rotation: triangles keep their facing)
        inFileUnits.V.col(0) *= -1.0;
        inFileUnits.V.col(1) *= -1.0;
        if (normals.rows() > 0) {
            normals.col(0) *= -1.0;
            normals.col(1) *= -1.0;
        }
    }

    std::string bytes;
    switch (format) {
        case MeshFormat::Ply: bytes = detail::encodePly(inFileUnits, o, normals); break;
        case MeshFormat::Stl: bytes = detail::encodeStl(path, inFileUnits, o); break;
        case MeshFormat::Obj: bytes = detail::encodeObj(inFileUnits, o, normals); break;
        case MeshFormat::Vtk: bytes = detail::encodeVtk(path, inFileUnits, o, normals, false); break;
        case MeshFormat::Vtp: bytes = detail::encodeVtk(path, inFileUnits, o, normals, true); break;
    }
    try {
        files::writeFileAtomically(path, bytes);  // never half a mesh over the old one
    } catch (const files::FileWriteError& e) {
        throw MeshFileError(e.what());
    }
}

}  // namespace planner::io

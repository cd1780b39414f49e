#include "logic/carried_attributes.h"

#include "logic/transfer_vertex_attributes.h"

#include "planner/io/mesh_io.h"
#include "planner/units.h"

namespace planner::fat_grafting {

CarriedAttributes carriedAttributes(const Json& source, const TriMesh& inputDm, const TriMesh& madeDm) {
    CarriedAttributes out;
    if (!source.is_object() || !source.contains("path") || !source["path"].is_string()) return out;
    const std::string path = source["path"].get<std::string>();
    io::ImportOptions options;
    const auto unit = parseLengthUnit(source.value("unit", std::string("dm")));
    options.unit = unit.value_or(LengthUnit::Decimetre);
    options.scale = source.contains("scale") && source["scale"].is_number() ? source["scale"].get<double>() : 1.0;
    io::ImportedMesh file;
    try {
        file = io::readMesh(path, options);
    } catch (const std::exception& e) {
        out.note = std::string("the model file cannot be read again for its colours and texture: ") + e.what();
        return out;
    }
    if (file.attributes.empty()) return out;
    if (source.contains("sha256") && source["sha256"].is_string() && source["sha256"].get<std::string>() != file.sha256) {
        out.note = path + " changed since it was loaded: its colours and texture are not carried to the result";
        return out;
    }
    if (file.mesh.V.rows() != inputDm.V.rows()) {
        out.note = path + " no longer has the model's vertices: its colours and texture are not carried";
        return out;
    }
    // The stored model is the file read the same way: the same bits, so its vertices are the file's.
    out.attributes = transferVertexAttributes(inputDm, file.attributes, madeDm.V);
    return out;
}

}  // namespace planner::fat_grafting

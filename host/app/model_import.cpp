#include "model_import.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "planner/io/mesh_io.h"

namespace planner::app {

namespace {

double extentInFileUnits(const io::ImportedMesh& imported) {
    if (imported.mesh.V.rows() == 0 || !(imported.toDecimetres > 0)) return 0.0;
    const Eigen::RowVector3d size = imported.mesh.V.colwise().maxCoeff() - imported.mesh.V.colwise().minCoeff();
    return size.maxCoeff() / imported.toDecimetres;
}

}  // namespace

std::optional<std::string> importModel(host::ModelStore& store, const std::string& path,
                                       std::optional<LengthUnit> unit, double scale, const AskUnit& askUnit) {
    if (!(scale > 0.0) || !std::isfinite(scale)) throw std::invalid_argument("the scale must be a positive number");
    io::ImportOptions options;
    options.unit = unit.value_or(LengthUnit::Decimetre);
    options.scale = scale;
    options.useStatedUnit = !unit.has_value();
    io::ImportedMesh imported = io::readMesh(path, options);
    LengthUnit used = options.unit;
    double usedScale = scale;
    if (!unit) {
        if (imported.statedUnit) {
            used = *imported.statedUnit;
        } else {
            const std::optional<UnitAndScale> asked = askUnit ? askUnit(path, extentInFileUnits(imported)) : std::optional<UnitAndScale>();
            if (!asked) return std::nullopt;
            if (!(asked->scale > 0.0) || !std::isfinite(asked->scale))
                throw std::invalid_argument("the scale must be a positive number");
            used = asked->unit;
            usedScale = asked->scale;
            // Read as `scale` decimetres above; rescale to what the person said one unit is.
            const double factor = lengthFactor(used, LengthUnit::Decimetre) * usedScale / scale;
            imported.mesh.V *= factor;
            imported.toDecimetres *= factor;
        }
    }
    Json metadata{{"source", {{"path", path}, {"format", imported.format}, {"unit", unitName(used)},
                              {"scale", usedScale}, {"to_dm", imported.toDecimetres}, {"sha256", imported.sha256}}}};
    if (!imported.warnings.empty()) metadata["source"]["warnings"] = imported.warnings;
    if (!imported.frame.empty()) metadata["source"]["frame"] = imported.frame;  // the file's SPACE= (RAS was turned into LPS)
    return store.add(std::filesystem::path(path).stem().string(), std::move(imported.mesh), std::move(metadata));
}

void exportModel(const host::StoredModel& model, const std::string& path, LengthUnit unit) {
    io::writeMesh(path, model.mesh, io::formatFromPath(path), unit);
}

}  // namespace planner::app

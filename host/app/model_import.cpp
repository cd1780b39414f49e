#include "model_import.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "planner/io/mesh_io.h"

namespace planner::app {

std::optional<std::string> importModel(host::ModelStore& store, const std::string& path,
                                       std::optional<LengthUnit> unit, double scale, const AskUnit& askUnit) {
    if (!(scale > 0.0) || !std::isfinite(scale)) throw std::invalid_argument("the scale must be a positive number");
    io::ImportOptions options;
    options.unit = unit.value_or(LengthUnit::Decimetre);
    options.scale = scale;
    options.useStatedUnit = !unit.has_value();
    io::ImportedMesh imported = io::readMesh(path, options);
    LengthUnit used = options.unit;
    if (!unit) {
        if (imported.statedUnit) {
            used = *imported.statedUnit;
        } else {
            const std::optional<LengthUnit> asked = askUnit ? askUnit(path) : std::optional<LengthUnit>();
            if (!asked) return std::nullopt;
            used = *asked;
            // Read as decimetres above; rescale to what the person said the file is in.
            const double factor = lengthFactor(used, LengthUnit::Decimetre);
            imported.mesh.V *= factor;
            imported.toDecimetres *= factor;
        }
    }
    Json metadata{{"source", {{"path", path}, {"format", imported.format}, {"unit", unitName(used)},
                              {"scale", scale}, {"to_dm", imported.toDecimetres}}}};
    if (!imported.warnings.empty()) metadata["source"]["warnings"] = imported.warnings;
    return store.add(std::filesystem::path(path).stem().string(), std::move(imported.mesh), std::move(metadata));
}

void exportModel(const host::StoredModel& model, const std::string& path, LengthUnit unit) {
    io::writeMesh(path, model.mesh, io::formatFromPath(path), unit);
}

}  // namespace planner::app

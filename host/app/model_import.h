#pragma once
// Importing and exporting model files for the window (the CLI's loadModelFile, plus asking
// for the unit when the file names none).
#include <functional>
#include <optional>
#include <string>

#include "planner/host/model_store.h"
#include "planner/units.h"

namespace planner::app {

// What one unit of a file is: `scale` times `unit` (the shared head scan: 0.5 dm).
struct UnitAndScale {
    LengthUnit unit = LengthUnit::Millimetre;
    double scale = 1.0;
};

// Asked when neither the caller nor the file gives a unit; nullopt cancels the import.
// `extentUnits`: the model's largest bounding-box side in the file's own units.
using AskUnit = std::function<std::optional<UnitAndScale>(const std::string& path, double extentUnits)>;

// Reads `path` through planner_io into the store. `unit` given: it wins (with `scale`). Not
// given: the file's stated unit (with `scale`), else askUnit's unit and scale. Returns the new
// id, or nullopt if cancelled.
// Throws io::MeshFileError / std::invalid_argument with a readable message.
std::optional<std::string> importModel(host::ModelStore& store, const std::string& path,
                                       std::optional<LengthUnit> unit, double scale, const AskUnit& askUnit);

// PLY/STL/OBJ by the extension, coordinates in `unit`.
void exportModel(const host::StoredModel& model, const std::string& path, LengthUnit unit);

}  // namespace planner::app

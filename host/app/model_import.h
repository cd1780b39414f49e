#pragma once
// Importing and exporting model files for the window (the CLI's loadModelFile, plus asking
// for the unit when the file names none).
#include <functional>
#include <optional>
#include <string>

#include "planner/host/model_store.h"
#include "planner/units.h"

namespace planner::app {

// Asked when neither the caller nor the file gives a unit; nullopt cancels the import.
using AskUnit = std::function<std::optional<LengthUnit>(const std::string& path)>;

// Reads `path` through planner_io into the store. `unit` given: it wins. Not given: the
// file's stated unit, else askUnit's answer. Returns the new id, or nullopt if cancelled.
// Throws io::MeshFileError / std::invalid_argument with a readable message.
std::optional<std::string> importModel(host::ModelStore& store, const std::string& path,
                                       std::optional<LengthUnit> unit, double scale, const AskUnit& askUnit);

// PLY/STL/OBJ by the extension, coordinates in `unit`.
void exportModel(const host::StoredModel& model, const std::string& path, LengthUnit unit);

}  // namespace planner::app

#pragma once
// Asks what one unit of a mesh file is (a unit and a scale: the shared head scan is 0.5 dm),
// shows the size that gives in mm, and remembers the last answer (QSettings) for the next file.
#include <optional>
#include <string>

#include "model_import.h"

class QWidget;

namespace planner::app {

// `extentUnits`: the file's bounding-box size in its own units (for the mm preview), or
// empty. nullopt when cancelled. The answer is remembered only when accepted.
std::optional<UnitAndScale> askUnitAndScale(QWidget* parent, const std::string& fileName,
                                            const std::optional<double>& extentUnits);

// The last accepted answer (mm, 1 when none).
UnitAndScale lastUnitAndScale();

}  // namespace planner::app

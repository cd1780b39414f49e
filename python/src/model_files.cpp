#include "model_files.h"

#include <stdexcept>

#include "errors.h"
#include "planner/geometry/markups.h"
#include "planner/io/mesh_io.h"
#include "planner/parse_number.h"
#include "planner/units.h"

namespace planner::python {

LoadedModel loadModelMm(const std::string& path, const std::string& units, const std::string& scaleText) {
    // planner-cli's checks (cli_plan.cpp) with its messages
    const auto unit = parseLengthUnit(units);
    if (!unit) throw InputError("--units must be mm, cm, dm or m, not \"" + units + "\"");
    double scale = 1.0;
    try {
        scale = parseDecimal(scaleText, "--scale", 1e-9, 1e9);
    } catch (const std::invalid_argument& e) {
        throw InputError(e.what());
    }
    if (!(scale > 0)) throw InputError("--scale must be positive");
    try {
        // readMesh multiplies the file's coordinates by lengthFactor(unit, dm) x scale; asked for
        // "decimetres" with mm-per-unit x scale, it gives mm by one product, and a file in mm at
        // scale 1 keeps its very bits (which mm_frame.h's dmFromMm then turns into the bits
        // planner-cli's store holds).
        io::ImportedMesh imported =
            io::readMesh(path, io::ImportOptions{LengthUnit::Decimetre, lengthFactor(*unit, LengthUnit::Millimetre) * scale});
        return LoadedModel{std::move(imported.mesh), std::move(imported.warnings)};
    } catch (const std::runtime_error& e) {
        throw InputError(e.what());
    }
}

LoadedMarkers loadMarkersMm(const std::string& path, const std::string& markup) {
    try {
        const geometry::Markups markups = geometry::readMarkups(path, geometry::markupsChoiceFrom(markup));
        LoadedMarkers out;
        for (const auto& p : markups.points) out.pointsMm.push_back(p.positionMm);
        for (const auto& note : markups.notes) out.notes.push_back(path + ": " + note);
        return out;
    } catch (const std::runtime_error& e) {
        throw InputError(e.what());
    }
}

}  // namespace planner::python

#pragma once
// Files in, as planner-cli reads them (--model/--units/--scale, --markers/--markup), with the
// lengths in millimetres. No Python here.
#include <string>
#include <vector>

#include "planner/mesh.h"

namespace planner::python {

struct LoadedModel {
    TriMesh mesh;  // V in mm (the file's coordinates x units x scale; RAS turned into LPS)
    std::vector<std::string> warnings;
};

struct LoadedMarkers {
    std::vector<Vec3> pointsMm;  // the model's frame, as the modules' markers.load reads them
    std::vector<std::string> notes;
};

// `units`, `scaleText` as planner-cli takes --units and --scale; throws InputError with its message.
LoadedModel loadModelMm(const std::string& path, const std::string& units, const std::string& scaleText);
// `markup`: a name or number, "" for the only one; throws InputError with planner-cli's message.
LoadedMarkers loadMarkersMm(const std::string& path, const std::string& markup);

}  // namespace planner::python

#pragma once
// Step 4's export: DIR/result.ply (in the input file's frame and unit), DIR/report.json,
// DIR/region-before.ply and DIR/region-after.ply (the closed region in metres, as simulated),
// DIR/region.json (the energy solved) and DIR/markers.mrk.json. Nothing half-written: the
// files go into a fresh DIR.tmp-XXXXXX that is renamed to DIR at the end. An existing DIR is
// replaced only when empty or when it holds a previous export of this module.
#include <stdexcept>
#include <string>
#include <vector>

#include "logic/marker_editor.h"
#include "logic/result_builder.h"
#include "planner/json.h"

namespace planner::fat_grafting {

class ExportError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// `inputSource` is the input model's metadata "source" ({path, unit, scale, to_dm}); without
// it result.ply is written in decimetres. Returns {out, files[], report}.
Json writeExport(const std::string& dir, const SimulationResult& result, const std::vector<Marker>& markers,
                 const Json& inputSource);

}  // namespace planner::fat_grafting

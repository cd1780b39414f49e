#pragma once
// Step 4's export: DIR/result.ply (in the input file's frame and unit, with its colours and
// texture coordinates; an OBJ's material in result.mtl, the image copied as texture.EXT),
// DIR/report.json, DIR/region-before.ply and DIR/region-after.ply (the closed region as simulated,
// in the same unit and frame as result.*: report.json "mesh_files"),
// DIR/region.json (the energy solved), DIR/markers.mrk.json and DIR/export-manifest.json (the
// list of files written). Nothing half-written: the files go into a fresh DIR.tmp-XXXXXX that
// becomes DIR, or whose files are renamed into an existing DIR one by one. An export never
// deletes a file it did not write: see planner/files/export_folder.h for who owns what.
#include <string>
#include <vector>

#include "logic/marker_editor.h"
#include "logic/result_builder.h"
#include "planner/files/export_folder.h"
#include "planner/json.h"
#include "planner/units.h"
#include "planner/vertex_attributes.h"

namespace planner::fat_grafting {

using ExportError = files::ExportFolderError;

// The module and the names its export writes (the manifest aside).
const files::ExportKind& exportKind();

// What the export adds that the result does not hold.
struct ExportExtras {
    Json inputs = nullptr;  // report.json's "inputs": {model: {path, sha256, unit, ...}, markers: {...}}
    std::string format;     // result.*'s format: "ply", "stl", "obj", "vtk", "vtp"; "" = the input's (else ply)
    // The input's colours and texture coordinates on the result's vertices (carried_attributes.h),
    // and why they are not when the file has some that could not be carried.
    VertexAttributes attributes;
    std::string attributesNote;
};

// `inputSource` is the input model's metadata "source" ({path, unit, scale, to_dm}); without
// it result.ply is written in decimetres. `force`: write into a folder that holds other files
// too (only this module's own file names are replaced). Returns {out, files[], report} (the
// report as written, docs/REPORT.md).
Json writeExport(const std::string& dir, const SimulationResult& result, const std::vector<Marker>& markers,
                 const Json& inputSource, bool force = false, const ExportExtras& extras = {});

// report.json: the result's report with schema_version, tool, inputs, the result's unit and
// what each volume means.
Json reportForExport(const Json& report, LengthUnit unit, double scale, const Json& inputs);

// Everything writeExport would refuse, checked before any work (and stale temporaries swept).
// Throws ExportError; returns {out, exists, own[], foreign[]}.
Json checkExportTarget(const std::string& dir, bool force = false);

}  // namespace planner::fat_grafting

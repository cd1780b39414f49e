#pragma once
// The compare module's export: DIR/compared.ply (or .stl/.obj/.vtk/.vtp, ExportData::format; the compared surface in A's file frame, as its
// SPACE= says, and unit, the signed distance in mm as the per-vertex scalar "quality": MeshLab
// and CloudCompare read it as such; vertex normals), DIR/distances.csv (vertex, x, y, z in that unit, distance_mm, covered,
// inside_outline), DIR/report.json (units in the keys), DIR/map.png (the map drawn headless with
// its colour bar, map_image.h) and DIR/export-manifest.json (the files
// written). The folder is replaced as planner/files/export_folder.h says: written beside DIR,
// then renamed or exchanged into place, stale temporaries of a killed run swept. An export never
// deletes or replaces a file it did not write: DIR must be absent, empty or an earlier export of
// this module (its manifest lists what it owns); `force` writes into a folder holding other
// files too, still replacing only this export's own names.
#include <string>
#include <vector>

#include "planner/files/export_folder.h"
#include "planner/json.h"
#include "planner/mesh.h"
#include "planner/units.h"

namespace planner::compare {

using ExportError = files::ExportFolderError;

// The module and the names its export writes (the manifest aside).
const files::ExportKind& exportKind();

struct ExportData {
    TriMesh meshDm;                   // the compared surface, decimetres
    std::vector<double> distanceMm;   // #V
    std::vector<char> covered, inside;  // #V
    Json report;
    Json inputSource;                 // A's metadata "source" ({unit, scale}): the unit of the files
    Json inputs = Json::object();     // report.json's "inputs": {a, b, markers, landmarks_a, landmarks_b}
    std::string format = "ply";       // compared.*: "ply", "stl", "obj", "vtk", "vtp", or "input" (A's, else ply)
};

// What export would refuse, checked before any work. Throws ExportError; returns {out, exists, own[], foreign[]}.
Json checkExportTarget(const std::string& dir, bool force);
// report.json: the result's report with module, schema_version, tool, inputs, the files' unit and
// what each volume means.
Json reportForExport(const Json& resultReport, LengthUnit unit, double scale, const Json& inputs);
// Writes the export; returns {out, files[], report} (the report as written, docs/REPORT.md). Throws ExportError.
Json writeExport(const std::string& dir, const ExportData& data, bool force);

}  // namespace planner::compare

#pragma once
// What every module's export does around its own files, once for all modules: the unit the
// input model's file was in (so the export writes back in it), and the answers of the
// `export.check` and `export` commands. The folder itself is export_folder.h's.
#include <filesystem>
#include <string>
#include <vector>

#include "planner/export.h"
#include "planner/files/export_folder.h"
#include "planner/json.h"
#include "planner/units.h"

namespace planner::sdk {

// A model file's length unit and the scale it was loaded with (file coordinates x unit x scale
// = the model's length).
struct FileUnit {
    LengthUnit unit = LengthUnit::Decimetre;
    double scale = 1.0;
};

// From a model's metadata "source" ({unit, scale, to_dm, ...}, as the host's model import writes
// it): its unit and scale (a scale that is not finite and positive is 1); without a known unit,
// decimetres scaled by to_dm when that is a finite positive number; without either, dm at scale 1.
PLANNER_API FileUnit fileUnitOfSource(const Json& source);

// export.check's answer for DIR (the text the user gave): {out, exists, own[], foreign[]}.
// Throws files::ExportFolderError as files::checkExportTarget does.
PLANNER_API Json exportCheckJson(const std::string& dirText, const files::ExportKind& kind, bool force);

// export's answer: {out: DIR, files: [the paths written, the manifest last], report}.
PLANNER_API Json exportWrittenJson(const std::filesystem::path& dir, const std::vector<std::filesystem::path>& written,
                                   const Json& report);

}  // namespace planner::sdk

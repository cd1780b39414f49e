#include "planner/sdk/module_export.h"

#include <cmath>

namespace planner::sdk {

FileUnit fileUnitOfSource(const Json& source) {
    FileUnit out;
    if (!source.is_object()) return out;
    if (source.contains("unit") && source["unit"].is_string()) {
        if (auto u = parseLengthUnit(source["unit"].get<std::string>())) {
            out.unit = *u;
            if (source.contains("scale") && source["scale"].is_number()) out.scale = source["scale"].get<double>();
            if (!(out.scale > 0) || !std::isfinite(out.scale)) out.scale = 1.0;
            return out;
        }
    }
    if (source.contains("to_dm") && source["to_dm"].is_number()) {
        const double toDm = source["to_dm"].get<double>();
        if (toDm > 0 && std::isfinite(toDm)) out.scale = toDm;
    }
    return out;
}

Json exportCheckJson(const std::string& dirText, const files::ExportKind& kind, bool force) {
    const std::filesystem::path dir = files::exportFolderPath(dirText);
    const files::ExportInspection found = files::checkExportTarget(dir, kind, force);
    return Json{{"out", dir.string()}, {"exists", found.exists}, {"own", found.own}, {"foreign", found.foreign}};
}

Json exportWrittenJson(const std::filesystem::path& dir, const std::vector<std::filesystem::path>& written, const Json& report) {
    Json paths = Json::array();
    for (const auto& f : written) paths.push_back(f.string());
    return Json{{"out", dir.string()}, {"files", paths}, {"report", report}};
}

}  // namespace planner::sdk

#include "logic/export_writer.h"

#include <cmath>
#include <filesystem>

#include "logic/unit_conversion.h"
#include "planner/files/write_file_atomically.h"
#include "planner/geometry/markups.h"
#include "planner/io/mesh_io.h"
#include "planner/units.h"

namespace planner::fat_grafting {
namespace fs = std::filesystem;
namespace {

void writeText(const fs::path& path, const std::string& text) { files::writeFileAtomically(path.string(), text); }

void sourceUnit(const Json& source, LengthUnit& unit, double& scale) {
    unit = LengthUnit::Decimetre;
    scale = 1.0;
    if (!source.is_object()) return;
    if (source.contains("unit") && source["unit"].is_string()) {
        if (auto u = parseLengthUnit(source["unit"].get<std::string>())) {
            unit = *u;
            if (source.contains("scale") && source["scale"].is_number()) scale = source["scale"].get<double>();
            if (!(scale > 0) || !std::isfinite(scale)) scale = 1.0;
            return;
        }
    }
    if (source.contains("to_dm") && source["to_dm"].is_number()) {
        const double toDm = source["to_dm"].get<double>();
        if (toDm > 0 && std::isfinite(toDm)) scale = toDm;
    }
}

TriMesh metresToDm(const TriMesh& m) {
    TriMesh dm = m;
    dm.V /= units::kMetresPerDm;
    return dm;
}

}  // namespace

const files::ExportKind& exportKind() {
    static const files::ExportKind kind{
        "fat-grafting", {"result.ply", "region-before.ply", "region-after.ply", "region.json", "markers.mrk.json", "report.json"}};
    return kind;
}

Json writeExport(const std::string& dirText, const SimulationResult& result, const std::vector<Marker>& markers,
                 const Json& inputSource, bool force) {
    const fs::path dir = files::exportFolderPath(dirText);
    if (!result.ok || result.meshDm.empty()) throw ExportError("there is no result to export");
    const auto written = files::writeExportFolder(dir, exportKind(), force, [&](const fs::path& tmp) {
        LengthUnit unit;
        double scale;
        sourceUnit(inputSource, unit, scale);
        io::writeMesh((tmp / "result.ply").string(), result.meshDm, io::MeshFormat::Ply, unit, scale);
        io::writeMesh((tmp / "region-before.ply").string(), metresToDm(result.closedBeforeM), io::MeshFormat::Ply,
                      LengthUnit::Metre);
        io::writeMesh((tmp / "region-after.ply").string(), metresToDm(result.closedAfterM), io::MeshFormat::Ply,
                      LengthUnit::Metre);
        writeText(tmp / "region.json", result.energy.dump(1) + "\n");
        geometry::Markups markups;
        markups.name = "fat-grafting outline";
        markups.type = "ClosedCurve";
        for (const auto& m : markers)
            markups.points.push_back({m.label, Vec3(m.position * (1.0 / units::kDmPerMm))});
        // What Slicer shows beside the curve: the region's area and the volume this run injected.
        const Json& r = result.report;
        if (r.contains("area_cm2") && r["area_cm2"].is_number())
            markups.measurements.push_back({"area", r["area_cm2"].get<double>(), "cm2"});
        if (r.contains("injected_cm3") && r["injected_cm3"].is_number())
            markups.measurements.push_back({"injected volume", r["injected_cm3"].get<double>(), "cm3"});
        writeText(tmp / "markers.mrk.json", geometry::markupsToJson(markups));
        Json report = result.report;
        report["result_unit"] = unitName(unit);
        report["result_scale"] = scale;
        writeText(tmp / "report.json", report.dump(2) + "\n");
        // In the order they reach DIR: the report and then the manifest last.
        return std::vector<std::string>{"result.ply",       "region-before.ply", "region-after.ply",
                                        "region.json",      "markers.mrk.json",  "report.json"};
    });
    Json filesJson = Json::array();
    for (const auto& f : written) filesJson.push_back(f.string());
    return Json{{"out", dir.string()}, {"files", filesJson}, {"report", result.report}};
}

Json checkExportTarget(const std::string& dirText, bool force) {
    const fs::path dir = files::exportFolderPath(dirText);
    const files::ExportInspection found = files::checkExportTarget(dir, exportKind(), force);
    return Json{{"out", dir.string()}, {"exists", found.exists}, {"own", found.own}, {"foreign", found.foreign}};
}

}  // namespace planner::fat_grafting

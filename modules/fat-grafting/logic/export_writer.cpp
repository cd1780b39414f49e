#include "logic/export_writer.h"

#include <stdlib.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "logic/unit_conversion.h"
#include "planner/geometry/markups.h"
#include "planner/io/mesh_io.h"
#include "planner/units.h"

namespace planner::fat_grafting {
namespace fs = std::filesystem;
namespace {

void writeText(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw ExportError("cannot write " + path.string());
}

bool isPreviousExport(const fs::path& dir) {
    std::ifstream in(dir / "report.json");
    if (!in) return false;
    const Json report = Json::parse(in, nullptr, false);
    return report.is_object() && report.value("module", "") == "fat-grafting";
}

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

fs::path makeTempDir(const fs::path& dir) {
    std::string pattern = dir.string() + ".tmp-XXXXXX";
    std::vector<char> buf(pattern.begin(), pattern.end());
    buf.push_back('\0');
    if (mkdtemp(buf.data()) == nullptr) throw ExportError("cannot create a folder beside " + dir.string());
    // mkdtemp makes it private (0700); the export is an ordinary folder.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    std::error_code ec;
    fs::permissions(buf.data(), static_cast<fs::perms>(0777 & ~mask), ec);
    return fs::path(buf.data());
}

}  // namespace

Json writeExport(const std::string& dirText, const SimulationResult& result, const std::vector<Marker>& markers,
                 const Json& inputSource) {
    if (dirText.empty()) throw ExportError("export needs an output folder (\"out\")");
    if (!result.ok || result.meshDm.empty()) throw ExportError("there is no result to export");
    const fs::path dir = fs::absolute(fs::path(dirText)).lexically_normal();
    std::error_code ec;
    if (fs::exists(dir, ec)) {
        if (!fs::is_directory(dir, ec)) throw ExportError(dir.string() + " exists and is not a folder");
        if (!fs::is_empty(dir, ec) && !isPreviousExport(dir))
            throw ExportError(dir.string() + " is not empty and holds no previous fat-grafting export: not overwriting it");
    }
    if (dir.has_parent_path()) {
        fs::create_directories(dir.parent_path(), ec);
        if (ec) throw ExportError("cannot create " + dir.parent_path().string() + ": " + ec.message());
    }

    const fs::path tmp = makeTempDir(dir);
    std::vector<std::string> files;
    try {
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
        markups.type = "ClosedCurve";
        for (const auto& m : markers)
            markups.points.push_back({m.label, Vec3(m.position * (1.0 / units::kDmPerMm))});
        writeText(tmp / "markers.mrk.json", geometry::markupsToJson(markups));
        Json report = result.report;
        report["result_unit"] = unitName(unit);
        report["result_scale"] = scale;
        writeText(tmp / "report.json", report.dump(2) + "\n");  // last: its presence marks a whole export
        files = {"result.ply", "report.json", "region-before.ply", "region-after.ply", "region.json", "markers.mrk.json"};

        fs::path old;
        if (fs::exists(dir)) {
            old = fs::path(tmp.string() + ".old");
            fs::rename(dir, old);
        }
        fs::rename(tmp, dir);
        if (!old.empty()) fs::remove_all(old, ec);
    } catch (const std::exception& e) {
        fs::remove_all(tmp, ec);
        throw ExportError(std::string("export to ") + dir.string() + " failed: " + e.what());
    }
    Json filesJson = Json::array();
    for (const auto& f : files) filesJson.push_back((dir / f).string());
    return Json{{"out", dir.string()}, {"files", filesJson}, {"report", result.report}};
}

}  // namespace planner::fat_grafting

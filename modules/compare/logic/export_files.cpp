#include "logic/export_files.h"

#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "planner/io/mesh_io.h"
#include "planner/io/provenance.h"
#include "planner/units.h"

namespace planner::compare {
namespace fs = std::filesystem;
namespace {

constexpr const char* kManifest = "export-manifest.json";
const std::vector<std::string>& knownFiles() {
    static const std::vector<std::string> files = {"compared.ply", "distances.csv", "report.json", kManifest};
    return files;
}
bool isKnown(const std::string& name) {
    return std::find(knownFiles().begin(), knownFiles().end(), name) != knownFiles().end();
}

fs::path folder(const std::string& text) {
    if (text.empty()) throw ExportError("export needs an output folder (\"out\")");
    fs::path dir = fs::absolute(fs::path(text)).lexically_normal();
    if (dir.filename().empty() && dir.has_parent_path() && dir != dir.root_path()) dir = dir.parent_path();
    return dir;
}

// What an earlier export of this module in `dir` wrote (its manifest, limited to our own names).
std::set<std::string> ownedNames(const fs::path& dir) {
    std::set<std::string> own;
    std::error_code ec;
    if (fs::symlink_status(dir / kManifest, ec).type() != fs::file_type::regular) return own;
    if (fs::file_size(dir / kManifest, ec) > (1u << 20)) return own;
    std::ifstream in(dir / kManifest);
    const Json manifest = Json::parse(in, nullptr, false);
    if (!manifest.is_object() || manifest.value("module", "") != "compare" || !manifest.contains("files") ||
        !manifest["files"].is_array())
        return own;
    for (const auto& f : manifest["files"])
        if (f.is_string() && isKnown(f.get<std::string>())) own.insert(f.get<std::string>());
    own.insert(kManifest);
    return own;
}

void writeText(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw ExportError("cannot write " + path.string());
}

void sourceUnit(const Json& source, LengthUnit& unit, double& scale) {
    unit = LengthUnit::Decimetre;
    scale = 1.0;
    if (!source.is_object() || !source.contains("unit") || !source["unit"].is_string()) return;
    if (auto u = parseLengthUnit(source["unit"].get<std::string>())) {
        unit = *u;
        if (source.contains("scale") && source["scale"].is_number()) scale = source["scale"].get<double>();
        if (!(scale > 0) || !std::isfinite(scale)) scale = 1.0;
    }
}

}  // namespace

Json checkExportTarget(const std::string& text, bool force) {
    const fs::path dir = folder(text);
    std::error_code ec;
    const auto status = fs::status(dir, ec);
    Json out{{"out", dir.string()}, {"exists", false}, {"own", Json::array()}, {"foreign", Json::array()}};
    if (status.type() == fs::file_type::not_found) {
        const fs::path parent = dir.parent_path();
        if (!fs::is_directory(parent, ec)) throw ExportError("cannot export into " + dir.string() + ": " + parent.string() + " is not a folder");
        if (access(parent.c_str(), W_OK) != 0) throw ExportError("cannot export into " + dir.string() + ": " + parent.string() + " is not writable");
        return out;
    }
    if (status.type() != fs::file_type::directory) throw ExportError("cannot export into " + dir.string() + ": it is not a folder");
    if (access(dir.c_str(), W_OK) != 0) throw ExportError("cannot export into " + dir.string() + ": it is not writable");
    out["exists"] = true;
    const std::set<std::string> own = ownedNames(dir);
    std::vector<std::string> foreign;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (own.count(name)) out["own"].push_back(name);
        else foreign.push_back(name);
    }
    std::sort(foreign.begin(), foreign.end());
    out["foreign"] = foreign;
    if (!foreign.empty() && !force)
        throw ExportError("the folder " + dir.string() + " holds files this export did not write (e.g. \"" + foreign.front() +
                          "\"): choose an empty or new folder, or force it (only the export's own files are replaced)");
    return out;
}

Json writeExport(const std::string& text, const ExportData& data, bool force) {
    checkExportTarget(text, force);
    const fs::path dir = folder(text);
    if (data.distanceMm.size() != static_cast<size_t>(data.meshDm.V.rows())) throw ExportError("there is no distance map to export");
    LengthUnit unit;
    double scale;
    sourceUnit(data.inputSource, unit, scale);
    // File coordinates: dm / (dm per file unit).
    const double dmPerFileUnit = lengthFactor(unit, LengthUnit::Decimetre) * scale;
    // In A's file frame too: a model stated in RAS was read into LPS (planner/io/mesh_io.h).
    const std::string frame = data.inputSource.is_object() ? data.inputSource.value("frame", std::string()) : std::string();
    Vertices V = data.meshDm.V / dmPerFileUnit;
    if (frame == "RAS") {
        V.col(0) *= -1.0;
        V.col(1) *= -1.0;
    }

    std::string pattern = dir.string() + ".tmp-XXXXXX";
    if (!mkdtemp(pattern.data())) throw ExportError("cannot create a temporary folder beside " + dir.string());
    const fs::path tmp(pattern);
    Json report;
    try {
        io::WriteOptions ply;
        ply.unit = unit;
        ply.scale = scale;
        ply.frame = frame;
        ply.normals = true;
        ply.vertexScalar = data.distanceMm;
        ply.scalarName = "signed distance to the reference surface, mm";
        io::writeMesh((tmp / "compared.ply").string(), data.meshDm, io::MeshFormat::Ply, ply);
        {
            std::ofstream csv(tmp / "distances.csv");
            csv << "vertex,x,y,z,distance_mm,covered,inside_outline\n";
            char line[256];
            for (Eigen::Index v = 0; v < V.rows(); ++v) {
                const size_t i = static_cast<size_t>(v);
                std::snprintf(line, sizeof line, "%lld,%.17g,%.17g,%.17g,%.17g,%d,%d\n", static_cast<long long>(v), V(v, 0),
                              V(v, 1), V(v, 2), data.distanceMm[i], data.covered[i] ? 1 : 0, data.inside[i] ? 1 : 0);
                csv << line;
            }
            csv.close();
            if (!csv) throw ExportError("cannot write distances.csv");
        }
        report = data.report;
        report["module"] = "compare";
        report["schema_version"] = io::kReportSchemaVersion;
        report["tool"] = {{"name", "surgery-planner"}, {"module", "compare"}, {"version", io::plannerVersion()}};
        report["inputs"] = data.inputs;
        report["file_unit"] = unitName(unit);
        report["file_scale"] = scale;
        // What each volume is (docs/REPORT.md); B is aligned onto A first.
        report["volumes_explained"] = {
            {"volume_between_cm3", "the solid between A and the aligned B inside the outline, over A's normals: "
                                   "positive where B lies outside A (swelling, a retained graft), negative inside"},
            {"volume_between_everywhere_cm3", "the same over the whole of A (two closed models: their volume difference)"},
            {"deficit_cm3", "--mirror only: volume_between_cm3 against A's mirror image: what the healthy side has more"},
            {"follow_up.retained_cm3", "volume_between_cm3 as the part of the injected volume that is still there"},
            {"follow_up.retention_percent", "retained_cm3 / injected_cm3 x 100"}};
        writeText(tmp / "report.json", report.dump(2) + "\n");
        const std::vector<std::string> files = {"compared.ply", "distances.csv", "report.json"};
        writeText(tmp / kManifest, Json{{"module", "compare"}, {"files", files}}.dump(2) + "\n");
        std::error_code ec;
        if (!fs::exists(dir, ec)) {
            fs::rename(tmp, dir);  // atomic: the whole export appears at once
        } else {
            const std::set<std::string> before = ownedNames(dir);
            for (const auto& name : files) fs::rename(tmp / name, dir / name);
            fs::rename(tmp / kManifest, dir / kManifest);  // last: it marks a complete export
            for (const auto& name : before)
                if (std::find(files.begin(), files.end(), name) == files.end() && name != kManifest) fs::remove(dir / name, ec);
            fs::remove_all(tmp, ec);
        }
        Json written = Json::array();
        for (const auto& f : files) written.push_back((dir / f).string());
        written.push_back((dir / kManifest).string());
        return Json{{"out", dir.string()}, {"files", written}, {"report", report}};
    } catch (const fs::filesystem_error& e) {
        std::error_code ec;
        fs::remove_all(tmp, ec);
        throw ExportError(std::string("cannot write the export: ") + e.what());
    } catch (...) {
        std::error_code ec;
        fs::remove_all(tmp, ec);
        throw;
    }
}

}  // namespace planner::compare

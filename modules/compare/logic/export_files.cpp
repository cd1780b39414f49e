#include "logic/export_files.h"

#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "planner/files/write_file_atomically.h"
#include "logic/map_image.h"
#include "planner/io/mesh_io.h"
#include "planner/io/png_image.h"
#include "planner/io/provenance.h"
#include "planner/sdk/module_export.h"
#include "planner/units.h"

namespace planner::compare {
namespace fs = std::filesystem;

const files::ExportKind& exportKind() {
    static const files::ExportKind kind{"compare",
                                        {"compared.ply", "compared.stl", "compared.obj", "compared.vtk", "compared.vtp",
                                         "distances.csv", "report.json", "map.png"}};
    return kind;
}

namespace {

// The format asked for; "input": A's when we write it, else PLY (as fat grafting's --out-format).
io::MeshFormat comparedFormat(const std::string& asked, const Json& inputSource) {
    const std::string name = asked == "input" ? (inputSource.is_object() ? inputSource.value("format", std::string()) : "")
                                              : (asked.empty() ? std::string("ply") : asked);
    if (auto f = io::formatFromName(name)) return *f;
    if (asked == "input") return io::MeshFormat::Ply;
    throw ExportError("the compared surface's format must be input, ply, stl, obj, vtk or vtp, not \"" + asked + "\"");
}

}  // namespace

Json checkExportTarget(const std::string& text, bool force) { return sdk::exportCheckJson(text, exportKind(), force); }

Json reportForExport(const Json& resultReport, LengthUnit unit, double scale, const Json& inputs) {
    Json report = resultReport;
    report["module"] = "compare";
    report["schema_version"] = io::kReportSchemaVersion;
    report["tool"] = {{"name", "surgery-planner"}, {"module", "compare"}, {"version", io::plannerVersion()}};
    report["inputs"] = inputs;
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
    return report;
}

Json writeExport(const std::string& text, const ExportData& data, bool force) {
    const fs::path dir = files::exportFolderPath(text);
    const size_t vertices = static_cast<size_t>(data.meshDm.V.rows());
    if (data.distanceMm.size() != vertices || data.covered.size() != vertices || data.inside.size() != vertices)
        throw ExportError("there is no distance map to export (its values do not match the compared surface)");
    const sdk::FileUnit file = sdk::fileUnitOfSource(data.inputSource);
    const LengthUnit unit = file.unit;
    const double scale = file.scale;
    // File coordinates: dm / (dm per file unit).
    const double dmPerFileUnit = lengthFactor(unit, LengthUnit::Decimetre) * scale;
    // In A's file frame too: a model stated in RAS was read into LPS (planner/io/mesh_io.h).
    const std::string frame = data.inputSource.is_object() ? data.inputSource.value("frame", std::string()) : std::string();
    Vertices V = data.meshDm.V / dmPerFileUnit;
    if (frame == "RAS") {
        V.col(0) *= -1.0;
        V.col(1) *= -1.0;
    }

    const io::MeshFormat format = comparedFormat(data.format, data.inputSource);
    const std::string meshName = std::string("compared.") + io::formatName(format);
    Json report;
    const auto written = files::writeExportFolder(dir, exportKind(), force, [&](const fs::path& tmp) {
        io::WriteOptions options;
        options.unit = unit;
        options.scale = scale;
        options.frame = frame;
        options.normals = true;
        options.vertexScalar = data.distanceMm;
        // PLY states it in a comment (the values are "quality"); VTK names the array with it.
        options.scalarName = format == io::MeshFormat::Ply ? "signed distance to the reference surface, mm" : "distance_mm";
        io::writeMesh((tmp / meshName).string(), data.meshDm, format, options);
        std::string csv = "vertex,x,y,z,distance_mm,covered,inside_outline\n";
        char line[256];
        for (Eigen::Index v = 0; v < V.rows(); ++v) {
            const size_t i = static_cast<size_t>(v);
            std::snprintf(line, sizeof line, "%lld,%.17g,%.17g,%.17g,%.17g,%d,%d\n", static_cast<long long>(v), V(v, 0),
                          V(v, 1), V(v, 2), data.distanceMm[i], data.covered[i] ? 1 : 0, data.inside[i] ? 1 : 0);
            csv += line;
        }
        files::writeFileAtomically((tmp / "distances.csv").string(), csv);
        report = reportForExport(data.report, unit, scale, data.inputs);
        files::writeFileAtomically((tmp / "report.json").string(), report.dump(2) + "\n");
        // The picture of the map, drawn without a display (map_image.h), in the report's colour range.
        const Json range = data.report.value("distance", Json()).value("colour_range_mm", Json());
        const double rangeMm = range.is_array() && range.size() == 2 && range[1].is_number() ? range[1].get<double>() : 1.0;
        io::writePng((tmp / "map.png").string(), renderDistanceMap(data.meshDm, data.distanceMm, data.covered, data.inside, rangeMm));
        return std::vector<std::string>{meshName, "distances.csv", "report.json", "map.png"};
    });
    return sdk::exportWrittenJson(dir, written, report);
}

}  // namespace planner::compare

#include "logic/export_writer.h"

#include <cctype>
#include <filesystem>

#include "logic/unit_conversion.h"
#include "planner/files/write_file_atomically.h"
#include "planner/geometry/markups.h"
#include "planner/io/mesh_io.h"
#include "planner/io/provenance.h"
#include "planner/sdk/module_export.h"
#include "planner/units.h"

namespace planner::fat_grafting {
namespace fs = std::filesystem;
namespace {

TriMesh metresToDm(const TriMesh& m) {
    TriMesh dm = m;
    dm.V /= units::kMetresPerDm;
    return dm;
}

// The format asked for, else the input model's when we write it, else PLY.
io::MeshFormat resultFormat(const std::string& asked, const Json& inputSource) {
    if (!asked.empty()) {
        if (auto f = io::formatFromName(asked)) return *f;
        throw ExportError("the result's format must be ply, stl, obj, vtk or vtp, not \"" + asked + "\"");
    }
    const std::string input = inputSource.is_object() ? inputSource.value("format", std::string()) : std::string();
    if (auto f = io::formatFromName(input)) return *f;
    return io::MeshFormat::Ply;
}

// The image formats a texture is copied in under our own name (texture.EXT); any other is named
// where it is.
const char* const kTextureExtensions[] = {".png", ".jpg", ".jpeg", ".bmp", ".tga", ".tif", ".tiff"};

// The texture image copied into `tmp` as texture.EXT: the name the mesh file gives it. "" when
// there is none to copy (the mesh names the image by its absolute path then).
std::string copyTexture(const std::string& image, const fs::path& tmp) {
    if (image.empty()) return {};
    std::string ext = fs::path(image).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    std::error_code ec;
    for (const char* known : kTextureExtensions)
        if (ext == known && fs::is_regular_file(image, ec)) {
            fs::copy_file(image, tmp / ("texture" + ext), fs::copy_options::overwrite_existing, ec);
            if (!ec) return "texture" + ext;
        }
    return {};
}

}  // namespace

const files::ExportKind& exportKind() {
    static const files::ExportKind kind = [] {
        files::ExportKind k{"fat-grafting",
                            {"result.ply", "result.stl", "result.obj", "result.mtl", "result.vtk", "result.vtp",
                             "region-before.ply", "region-after.ply", "region.json", "markers.mrk.json", "report.json"}};
        for (const char* ext : kTextureExtensions) k.files.push_back(std::string("texture") + ext);
        return k;
    }();
    return kind;
}

namespace {

// report.json "vertex_attributes": what of the input's colours and texture result.* carries.
Json attributesJson(const VertexAttributes& a, const std::string& note) {
    Json j{{"colours", a.colours.rows() > 0}, {"texture_coordinates", a.uv.rows() > 0}};
    if (a.uv.rows() > 0) j["texture_image"] = a.textureImage.empty() ? Json(nullptr) : Json(a.textureImage);
    if (!note.empty()) j["note"] = note;
    j["how"] = "the input's vertices that the run left where they were keep their values byte for byte; added vertices and "
               "those the remeshing slid along the surface take the barycentric blend of the input triangle they lie on";
    return j;
}

}  // namespace

Json reportForExport(const Json& resultReport, LengthUnit unit, double scale, const Json& inputs) {
    Json report = resultReport;
    report["schema_version"] = io::kReportSchemaVersion;
    report["tool"] = {{"name", "surgery-planner"}, {"module", "fat-grafting"}, {"version", io::plannerVersion()}};
    report["inputs"] = inputs.is_null() ? Json::object() : inputs;
    report["result_unit"] = unitName(unit);
    report["result_scale"] = scale;
    // The volumes are of a closed model: the region's skin closed by `closing` (a fan of
    // triangles over its rim), not of tissue. What each one is (docs/REPORT.md):
    report["volumes_explained"] = {
        {"requested_cm3", "the volume asked for (negative: liposuction)"},
        {"injected_cm3", "the volume the result adds to the scan as loaded: volume_after_cm3 - volume_before_cm3 "
                         "+ refinement_volume_cm3; equals requested_cm3 when the run converged"},
        {"removed_cm3", "liposuction only: -injected_cm3"},
        {"volume_before_cm3", "the closed region (skin inside the outline and the feathering band, closed by "
                              "`closing`) before the run; depends on the closing, not a tissue volume"},
        {"volume_after_cm3", "the same closed region after the run"},
        {"target_volume_cm3", "what the solver aimed for: volume_before_cm3 + requested_cm3 - refinement_volume_cm3"},
        {"refinement_volume_cm3", "the volume the region's refinement to target_edge_mm itself added to the model"},
        {"region.volume_fan_cm3", "the region inside the outline closed by the fan, before the run"},
        {"region.volume_double_layer_cm3", "the same closed by a double layer (0 by construction)"}};
    return report;
}

Json writeExport(const std::string& dirText, const SimulationResult& result, const std::vector<Marker>& markers,
                 const Json& inputSource, bool force, const ExportExtras& extras) {
    const fs::path dir = files::exportFolderPath(dirText);
    if (!result.ok || result.meshDm.empty()) throw ExportError("there is no result to export");
    Json report;
    const auto written = files::writeExportFolder(dir, exportKind(), force, [&](const fs::path& tmp) {
        const auto [unit, scale] = sdk::fileUnitOfSource(inputSource);
        // result.* in the input's format (or the one asked for), unit and frame, with the signed
        // displacement (mm, + outward) per vertex where the format has room for it, and normals.
        const io::MeshFormat format = resultFormat(extras.format, inputSource);
        const std::string resultName = std::string("result.") + io::formatName(format);
        io::WriteOptions options;
        options.unit = unit;
        options.scale = scale;
        options.frame = inputSource.is_object() ? inputSource.value("frame", std::string()) : std::string();
        options.normals = true;
        if (result.signedDisplacementMm.size() == static_cast<std::size_t>(result.meshDm.V.rows())) {
            options.vertexScalar = result.signedDisplacementMm;
            options.scalarName = "displacement_mm";
        }
        std::vector<std::string> names{resultName};
        // STL has no field for them.
        const bool withAttributes = format != io::MeshFormat::Stl &&
                                    (extras.attributes.colours.rows() == result.meshDm.V.rows() ||
                                     extras.attributes.uv.rows() == result.meshDm.V.rows());
        std::string attributesNote = extras.attributesNote;
        if (format == io::MeshFormat::Stl && !extras.attributes.empty())
            attributesNote = "STL has no field for the model's colours and texture: not carried (use --out-format ply, obj or vtp)";
        std::string textureFile;
        if (withAttributes) {
            options.attributes = extras.attributes;
            textureFile = copyTexture(extras.attributes.textureImage, tmp);
            if (!textureFile.empty()) {
                options.attributes.textureImage = textureFile;  // beside the mesh file, as it names it
                names.push_back(textureFile);
            }
        }
        io::writeMesh((tmp / resultName).string(), result.meshDm, format, options);
        if (format == io::MeshFormat::Obj && options.attributes.uv.rows() > 0 && !options.attributes.textureImage.empty())
            names.push_back("result.mtl");
        // The region files in the result's unit, scale and frame: one unit for every mesh of the folder.
        io::WriteOptions region;
        region.unit = unit;
        region.scale = scale;
        region.frame = options.frame;
        io::writeMesh((tmp / "region-before.ply").string(), metresToDm(result.closedBeforeM), io::MeshFormat::Ply, region);
        io::writeMesh((tmp / "region-after.ply").string(), metresToDm(result.closedAfterM), io::MeshFormat::Ply, region);
        files::writeFileAtomically((tmp / "region.json").string(), result.energy.dump(1) + "\n");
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
        files::writeFileAtomically((tmp / "markers.mrk.json").string(), geometry::markupsToJson(markups));
        report = reportForExport(result.report, unit, scale, extras.inputs);
        report["mesh_files"] = {{"files", Json::array({resultName, "region-before.ply", "region-after.ply"})},
                                {"unit", unitName(unit)},
                                {"scale", scale},
                                {"frame", options.frame.empty() ? Json(nullptr) : Json(options.frame)}};
        if (withAttributes || !attributesNote.empty())
            report["vertex_attributes"] = attributesJson(options.attributes, attributesNote);
        files::writeFileAtomically((tmp / "report.json").string(), report.dump(2) + "\n");
        // In the order they reach DIR: the report and then the manifest last.
        for (const char* name : {"region-before.ply", "region-after.ply", "region.json", "markers.mrk.json", "report.json"})
            names.push_back(name);
        return names;
    });
    return sdk::exportWrittenJson(dir, written, report);
}

Json checkExportTarget(const std::string& dirText, bool force) { return sdk::exportCheckJson(dirText, exportKind(), force); }

}  // namespace planner::fat_grafting

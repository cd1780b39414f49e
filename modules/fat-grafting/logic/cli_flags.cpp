#include "logic/cli_flags.h"

namespace planner::fat_grafting {

using sdk::CliFlag;
using K = sdk::CliFlagKind;

const std::vector<CliFlag>& cliFlags() {
    static const std::vector<CliFlag> flags = {
        {"model", "", K::InputFile, "", 0, 0, {}, "", true,
         "the patient's surface scan (its frame and unit are kept in result.*)", "ply,stl,obj,off,gltf,glb,vtk,vtp"},
        {"units", "", K::Choice, "", 0, 0, {"mm", "cm", "dm", "m"}, "dm", false, "what one unit of the model file is", ""},
        {"scale", "", K::Number, "", 1e-9, 1e9, {}, "1", false, "a factor on top of --units", ""},
        {"markers", "", K::InputFile, "", 0, 0, {}, "", true,
         "the outline: a 3D Slicer markups file (RAS or LPS, any unit of its schema)", "mrk.json,json"},
        {"markup", "", K::Text, "", 0, 0, {}, "", false,
         "which markup of a file holding several: its name or number (from 0)", ""},
        {"volume-cm3", "volume_cm3", K::Number, "cm3", -5000, 5000, {}, "10", true,
         "the volume to inject; negative = liposuction", ""},
        {"preset", "preset", K::Choice, "", 0, 0, {"clinical", "thesis"}, "clinical", false,
         "clinical: skin with bending, clamped rim, deep layer, potential load; thesis: the source system", ""},
        {"closing", "closing", K::Choice, "", 0, 0, {"fan", "double-layer"}, "fan", false,
         "how the open region is closed to measure its volume", ""},
        {"solver", "solver", K::Choice, "", 0, 0, {"equilibrium", "xpbd", "pbd-thesis"}, "equilibrium", false,
         "the soft-body solver", ""},
        {"gravity", "gravity", K::Choice, "", 0, 0, {"on", "off"}, "on", false, "gravity on the tissue", ""},
        {"density", "density_kg_m3", K::Number, "kg/m3", 0, 5000, {}, "900", false,
         "density of the injected fat (hydrostatic load)", ""},
        {"stiffness", "stiffness_n_per_m", K::Number, "N/m", 1e-6, 1e9, {}, "50", false, "stiffness of every spring", ""},
        {"damping", "damping", K::Number, "", 0, 1, {}, "0.05", false, "velocity damping of the PBD/XPBD solvers", ""},
        {"tolerance", "tolerance", K::Number, "", 1e-14, 0.1, {}, "1e-08", false, "normalised residual to stop at", ""},
        {"time-budget-s", "time_budget_s", K::Number, "s", 0.01, 3600, {}, "30", false,
         "the solver's time limit (exit 3 when reached)", ""},
        {"max-iterations", "max_iterations", K::Integer, "", 1, 1e8, {}, "100000", false,
         "the solver's iteration limit (exit 3 when reached)", ""},
        {"target-edge-mm", "target_edge_mm", K::Number, "mm", 0.2, 100, {}, "1.5", false,
         "edge length the region is refined to before simulating", ""},
        {"snap-tolerance-mm", "snap_tolerance_mm", K::Number, "mm", 0.001, 1000, {}, "5", false,
         "farthest a marker may be from the surface", ""},
        {"tissue-thickness-mm", "tissue_thickness_mm", K::Number, "mm", 0.1, 100, {}, "10", false,
         "tissue mass per area = 1000 kg/m3 x this", ""},
        {"bending-stiffness-n-m", "bending_stiffness_n_m", K::Number, "N m", 0, 1, {}, "0.000125", false,
         "advanced: skin bending stiffness D = E t^3/(12(1-nu^2))", ""},
        {"clamped-rim", "clamped_rim", K::Choice, "", 0, 0, {"on", "off"}, "on", false,
         "advanced: bending hinges across the rim to the unmoved skin", ""},
        {"hydrostatic-load", "hydrostatic_load", K::Choice, "", 0, 0, {"potential", "column"}, "potential", false,
         "advanced: the load as a potential, or the source system's column load", ""},
        {"deep-layer", "deep_layer", K::Choice, "", 0, 0, {"on", "off"}, "on", false,
         "advanced: the one-sided foundation under the skin", ""},
        {"deep-layer-stiffness-n-m3", "deep_layer_stiffness_n_m3", K::Number, "N/m3", 0, 1e13, {}, "1e+09", false,
         "advanced: the deep layer's penalty stiffness", ""},
        {"outline", "outline", K::Choice, "", 0, 0, {"smooth", "polygon"}, "smooth", false,
         "the region's outline: a spline through the markers, or straight cuts (the source system)", ""},
        {"feather-mm", "feather_mm", K::Number, "mm", 0, 30, {}, "10", false,
         "band of skin outside the outline that moves with the graft", ""},
        {"out", "", K::OutputDir, "", 0, 0, {}, "", true,
         "the output folder (absent, empty or an earlier export)", ""},
        {"out-format", "", K::Choice, "", 0, 0, {"input", "ply", "stl", "obj", "vtk", "vtp"}, "input", false,
         "the format of result.*: input = the model's own (ply for formats we do not write)", ""},
        {"force", "", K::Switch, "", 0, 0, {}, "", false,
         "write into a folder holding other files too (only the export's own names are replaced)", ""},
    };
    return flags;
}

Json cliFlagsDescription() {
    return sdk::cliFlagsJson("fat-grafting", "Fat grafting",
                             "Simulates a fat graft (or liposuction) of a given volume in a region outlined by markers "
                             "on a surface scan, and writes the result, its report and the region before and after.",
                             cliFlags(),
                             {{"injected_cm3", "injected_cm3", "cm3", "the volume the result adds to the scan"},
                              {"area_cm2", "area_cm2", "cm2", "the area inside the outline"},
                              {"max_displacement_mm", "max_displacement_mm", "mm", "the largest displacement of the skin"},
                              {"volume_before_cm3", "volume_before_cm3", "cm3", "the closed region before (docs/REPORT.md)"},
                              {"volume_after_cm3", "volume_after_cm3", "cm3", "the closed region after"}});
}

}  // namespace planner::fat_grafting

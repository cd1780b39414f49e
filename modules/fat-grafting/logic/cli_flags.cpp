#include "logic/cli_flags.h"

#include "logic/parameter_table.h"

namespace planner::fat_grafting {

using sdk::CliFlag;
using K = sdk::CliFlagKind;

const std::vector<CliFlag>& cliFlags() {
    static const std::vector<CliFlag> flags = [] {
        std::vector<CliFlag> head = {
        {"model", "", K::InputFile, "", 0, 0, {}, "", true,
         "the patient's surface scan (its frame and unit are kept in result.*)", "ply,stl,obj,off,gltf,glb,vtk,vtp"},
        {"units", "", K::Choice, "", 0, 0, {"mm", "cm", "dm", "m"}, "dm", false, "what one unit of the model file is", ""},
        {"scale", "", K::Number, "", 1e-9, 1e9, {}, "1", false, "a factor on top of --units", ""},
        {"markers", "", K::InputFile, "", 0, 0, {}, "", true,
         "the outline: a 3D Slicer markups file (RAS or LPS, any unit of its schema)", "mrk.json,json"},
        {"markup", "", K::Text, "", 0, 0, {}, "", false,
         "which markup of a file holding several: its name or number (from 0)", ""},
        };
        // The parameters' flags, from the one parameter table (logic/parameter_table.cpp).
        const std::vector<CliFlag> parameters = parameterTable().cliFlags();
        head.insert(head.end(), parameters.begin(), parameters.end());
        const std::vector<CliFlag> tail = {
        {"out", "", K::OutputDir, "", 0, 0, {}, "", true,
         "the output folder (absent, empty or an earlier export)", ""},
        {"out-format", "", K::Choice, "", 0, 0, {"input", "ply", "stl", "obj", "vtk", "vtp"}, "input", false,
         "the format of result.*: input = the model's own (ply for formats we do not write)", ""},
        {"force", "", K::Switch, "", 0, 0, {}, "", false,
         "write into a folder holding other files too (only the export's own names are replaced)", ""},
        };
        head.insert(head.end(), tail.begin(), tail.end());
        return head;
    }();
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

#include "logic/cli_flags.h"

#include "logic/parameter_table.h"

namespace planner::compare {

using sdk::CliFlag;
using K = sdk::CliFlagKind;

const std::vector<CliFlag>& cliFlags() {
    static const char* kModels = "ply,stl,obj,off,gltf,glb,vtk,vtp";
    static const std::vector<CliFlag> flags = [] {
        std::vector<CliFlag> list = {
        {"a", "", K::InputFile, "", 0, 0, {}, "", true, "the reference model (before; or the face to mirror)", kModels},
        {"b", "", K::InputFile, "", 0, 0, {}, "", false, "the compared model (after); leave out with --mirror", kModels},
        {"units", "", K::Choice, "", 0, 0, {"mm", "cm", "dm", "m"}, "dm", false, "what one unit of the model files is", ""},
        {"scale", "", K::Number, "", 1e-9, 1e9, {}, "1", false, "a factor on top of --units", ""},
        {"markers", "", K::InputFile, "", 0, 0, {}, "", false,
         "the graft's outline on A: a 3D Slicer markups file (with --mirror: the affected side)", "mrk.json,json"},
        {"markup", "", K::Text, "", 0, 0, {}, "", false, "which markup of a file holding several: its name or number", ""},
        {"landmarks-a", "", K::InputFile, "", 0, 0, {}, "", false, "landmarks on A (with --align landmarks...)", "mrk.json,json"},
        {"landmarks-b", "", K::InputFile, "", 0, 0, {}, "", false, "the same landmarks on B", "mrk.json,json"},
        };
        // The parameters' flags, from the one parameter table (logic/parameter_table.cpp).
        const std::vector<CliFlag> parameters = parameterTable().cliFlags();
        list.insert(list.end(), parameters.begin(), parameters.end());
        const std::vector<CliFlag> tail = {
        {"out", "", K::OutputDir, "", 0, 0, {}, "", true, "the output folder (absent, empty or an earlier export)", ""},
        {"out-format", "", K::Choice, "", 0, 0, {"input", "ply", "stl", "obj", "vtk", "vtp"}, "ply", false,
         "the format of compared.*: input = A's own (ply for formats we do not write)", ""},
        {"force", "", K::Switch, "", 0, 0, {}, "", false,
         "write into a folder holding other files too (only the export's own names are replaced)", ""},
        };
        list.insert(list.end(), tail.begin(), tail.end());
        return list;
    }();
    return flags;
}

Json cliFlagsDescription() {
    return sdk::cliFlagsJson("compare", "Compare",
                             "Aligns a second scan (after) onto a first (before), or a face onto its mirror image, and "
                             "measures the distance map and the volume between them in the outlined region.",
                             cliFlags(),
                             {{"volume_between_cm3", "volume_between_cm3", "cm3", "between A and B inside the outline"},
                              {"volume_between_everywhere_cm3", "volume_between_everywhere_cm3", "cm3",
                               "between A and B over the whole of A"},
                              {"retention_percent", "follow_up.retention_percent", "%",
                               "the share of the injected volume still there (with --injected-cm3)"}});
}

}  // namespace planner::compare

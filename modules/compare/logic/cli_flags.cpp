#include "logic/cli_flags.h"

namespace planner::compare {

using sdk::CliFlag;
using K = sdk::CliFlagKind;

const std::vector<CliFlag>& cliFlags() {
    static const char* kModels = "ply,stl,obj,off,gltf,glb,vtk,vtp";
    static const std::vector<CliFlag> flags = {
        {"a", "", K::InputFile, "", 0, 0, {}, "", true, "the reference model (before; or the face to mirror)", kModels},
        {"b", "", K::InputFile, "", 0, 0, {}, "", false, "the compared model (after); leave out with --mirror", kModels},
        {"mirror", "mirror", K::Switch, "", 0, 0, {}, "", false,
         "compare --a with its own mirror image (mid-sagittal plane found by ICP)", ""},
        {"mirror-plane", "mirror_plane", K::Choice, "", 0, 0, {"automatic", "landmarks"}, "automatic", false,
         "with --mirror: the plane by ICP, or from symmetric pairs (--landmarks-a one side, --landmarks-b the other, on A)", ""},
        {"units", "", K::Choice, "", 0, 0, {"mm", "cm", "dm", "m"}, "dm", false, "what one unit of the model files is", ""},
        {"scale", "", K::Number, "", 1e-9, 1e9, {}, "1", false, "a factor on top of --units", ""},
        {"markers", "", K::InputFile, "", 0, 0, {}, "", false,
         "the graft's outline on A: a 3D Slicer markups file (with --mirror: the affected side)", "mrk.json,json"},
        {"markup", "", K::Text, "", 0, 0, {}, "", false, "which markup of a file holding several: its name or number", ""},
        {"align", "align", K::Choice, "", 0, 0, {"icp", "landmarks", "landmarks+icp", "none"}, "icp", false,
         "how B is brought onto A", ""},
        {"landmarks-a", "", K::InputFile, "", 0, 0, {}, "", false, "landmarks on A (with --align landmarks...)", "mrk.json,json"},
        {"landmarks-b", "", K::InputFile, "", 0, 0, {}, "", false, "the same landmarks on B", "mrk.json,json"},
        {"injected-cm3", "injected_cm3", K::Number, "cm3", 0, 1000, {}, "0", false,
         "the volume injected (follow-up: retention); 0 = none", ""},
        {"keep-fraction", "keep_fraction", K::Number, "", 0.3, 1, {}, "0.9", false,
         "trimmed ICP: the share of best-matching pairs that drives each step", ""},
        {"exclude-margin-mm", "exclude_margin_mm", K::Number, "mm", 0, 100, {}, "20", false,
         "the outline grown by this is kept out of the alignment", ""},
        {"range-mm", "range_mm", K::Number, "mm", 0, 1000, {}, "0", false,
         "colour range +-range; 0 = automatic (98th percentile)", ""},
        {"max-iterations", "max_iterations", K::Integer, "", 1, 1000, {}, "60", false, "ICP iterations", ""},
        {"out", "", K::OutputDir, "", 0, 0, {}, "", true, "the output folder (absent, empty or an earlier export)", ""},
        {"out-format", "", K::Choice, "", 0, 0, {"input", "ply", "stl", "obj", "vtk", "vtp"}, "ply", false,
         "the format of compared.*: input = A's own (ply for formats we do not write)", ""},
        {"force", "", K::Switch, "", 0, 0, {}, "", false,
         "write into a folder holding other files too (only the export's own names are replaced)", ""},
    };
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

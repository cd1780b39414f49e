#include "logic/parameter_table.h"

#include <string>

namespace planner::compare {
namespace {

using sdk::ParamGroup;
using sdk::ParamKind;
using CompareParameter = sdk::Parameter<Parameters>;

CompareParameter compareNumber(sdk::ParamSpec spec, double Parameters::*field) {
    return {std::move(spec), [field](const Parameters& p) { return Json(p.*field); },
            [field](Parameters& p, const Json& v) { p.*field = v.get<double>(); }};
}

std::vector<CompareParameter> compareParameters() {
    std::vector<CompareParameter> t;
    // The key, flag, kind, unit, min, max, step, choices, label, help, group.
    t.push_back({{"align", "align", ParamKind::Choice, "", 0, 0, 0, {"icp", "landmarks", "landmarks+icp", "none"}, "Alignment",
                  "how B is brought onto A: ICP (surface, trimmed; the outline kept out), landmarks, landmarks then ICP, "
                  "or none (already aligned)"},
                 [](const Parameters& p) { return Json(alignName(p.align)); },
                 [](Parameters& p, const Json& v) { p.align = parseAlign(v.get<std::string>()); }});
    t.back().spec.choiceLabels = {"ICP (surface, trimmed; the outline kept out)", "landmarks", "landmarks, then ICP",
                                  "none (already aligned)"};
    t.push_back({{"mirror", "mirror", ParamKind::Switch, "", 0, 0, 0, {}, "Mirror A across its mid-sagittal plane (B is not used)",
                  "compare A with its own mirror image, the mid-sagittal plane found by ICP or from landmark pairs"},
                 [](const Parameters& p) { return Json(p.mirror); },
                 [](Parameters& p, const Json& v) { p.mirror = v.get<bool>(); }});
    t.push_back({{"mirror_plane", "mirror-plane", ParamKind::Choice, "", 0, 0, 0, {"automatic", "landmarks"}, "Mirror plane",
                  "with mirror: the plane found by ICP, or from symmetric landmark pairs (landmarks A on one side, "
                  "landmarks B their partners on the other, both on A)"},
                 [](const Parameters& p) { return Json(p.mirrorFromLandmarks ? "landmarks" : "automatic"); },
                 [](Parameters& p, const Json& v) { p.mirrorFromLandmarks = v.get<std::string>() == "landmarks"; }});
    t.back().spec.choiceLabels = {"automatic (A aligned onto its own reflection)",
                                  "from symmetric landmark pairs (step 2)"};
    t.push_back(compareNumber({"injected_cm3", "injected-cm3", ParamKind::Number, "cm³", 0, 1000, 0.5, {},
                               "Injected volume (follow-up)", "the volume injected (follow-up: retention); 0 = none"},
                              &Parameters::injectedCm3));
    t.push_back(compareNumber({"keep_fraction", "keep-fraction", ParamKind::Number, "", 0.3, 1, 0.05, {}, "Share of pairs kept",
                               "trimmed ICP: the share of best-matching pairs that drives each step"},
                              &Parameters::keepFraction));
    t.push_back(compareNumber({"exclude_margin_mm", "exclude-margin-mm", ParamKind::Number, "mm", 0, 100, 1, {},
                               "Margin around the outline kept out of the alignment",
                               "the outline grown by this is kept out of the alignment"},
                              &Parameters::excludeMarginMm));
    t.push_back(compareNumber({"range_mm", "range-mm", ParamKind::Number, "mm", 0, 1000, 0.5, {}, "Colour range ±",
                               "colour range ±range; 0 = automatic (98th percentile)"},
                              &Parameters::rangeMm));
    t.push_back({{"max_iterations", "max-iterations", ParamKind::Integer, "", 1, 1000, 1, {}, "ICP iterations",
                  "the most ICP iterations", ParamGroup::Advanced},
                 [](const Parameters& p) { return Json(p.maxIterations); },
                 [](Parameters& p, const Json& v) { p.maxIterations = static_cast<int>(v.get<long long>()); }});
    return t;
}

}  // namespace

const sdk::ParameterTable<Parameters>& parameterTable() {
    static const sdk::ParameterTable<Parameters> table(compareParameters());
    return table;
}

}  // namespace planner::compare

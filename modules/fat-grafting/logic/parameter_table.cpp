#include "logic/parameter_table.h"

#include <string>

namespace planner::fat_grafting {
namespace {

using sdk::ParamGroup;
using sdk::ParamKind;
using FatGraftingParameter = sdk::Parameter<Parameters>;

// A number field of Parameters, as an entry (most parameters are one).
FatGraftingParameter numberParameter(sdk::ParamSpec spec, double Parameters::*field) {
    return {std::move(spec), [field](const Parameters& p) { return Json(p.*field); },
            [field](Parameters& p, const Json& v) { p.*field = v.get<double>(); }};
}

FatGraftingParameter onOffParameter(sdk::ParamSpec spec, bool Parameters::*field) {
    spec.kind = ParamKind::OnOff;
    return {std::move(spec), [field](const Parameters& p) { return Json(p.*field); },
            [field](Parameters& p, const Json& v) { p.*field = v.get<bool>(); }};
}

// A two-valued choice held as a bool (true = the first choice).
FatGraftingParameter twoChoiceParameter(sdk::ParamSpec spec, bool Parameters::*field) {
    spec.kind = ParamKind::Choice;
    const std::string yes = spec.choices.at(0), no = spec.choices.at(1);
    return {std::move(spec), [field, yes, no](const Parameters& p) { return Json(p.*field ? yes : no); },
            [field, yes](Parameters& p, const Json& v) { p.*field = v.get<std::string>() == yes; }};
}

std::vector<FatGraftingParameter> fatGraftingParameters() {
    std::vector<FatGraftingParameter> t;
    // The key, flag, kind, unit, min, max, step, choices, label, help, group, required, first.
    t.push_back(numberParameter({"volume_cm3", "volume-cm3", ParamKind::Number, "cm³", -5000, 5000, 0.5, {}, "Volume to inject",
                             "the volume of fat to inject; negative = liposuction", ParamGroup::Basic, true},
                            &Parameters::volumeCm3));
    t.push_back({{"preset", "preset", ParamKind::Choice, "", 0, 0, 0, {"clinical", "thesis"}, "Tissue model",
                  "clinical: skin with bending, clamped rim, deep layer, potential load, equilibrium solver; thesis: the "
                  "source system (membrane, fixed rim, column load, pbd-thesis); applied before the other keys",
                  ParamGroup::Advanced, false, true},
                 [](const Parameters& p) { return Json(p.preset); },
                 [](Parameters& p, const Json& v) { applyPreset(v.get<std::string>(), p); }});
    t.back().spec.choiceLabels = {"clinical", "thesis (the source system)"};
    t.push_back({{"closing", "closing", ParamKind::Choice, "", 0, 0, 0, {"fan", "double-layer"}, "Closing",
                  "how the open region is closed to measure its volume"},
                 [](const Parameters& p) { return Json(p.closing == geometry::Closing::Fan ? "fan" : "double-layer"); },
                 [](Parameters& p, const Json& v) {
                     p.closing = v.get<std::string>() == "fan" ? geometry::Closing::Fan : geometry::Closing::DoubleLayer;
                 }});
    t.back().spec.choiceLabels = {"fan", "double layer"};
    t.push_back({{"solver", "solver", ParamKind::Choice, "", 0, 0, 0, {"equilibrium", "xpbd", "pbd-thesis"}, "Solver",
                  "the soft-body solver: equilibrium is exact and fast"},
                 [](const Parameters& p) { return Json(physics::solverName(p.solver)); },
                 [](Parameters& p, const Json& v) { physics::parseSolverKind(v.get<std::string>(), p.solver); }});
    t.back().spec.choiceLabels = {"equilibrium (fast, exact)", "XPBD", "PBD (thesis)"};
    t.push_back(onOffParameter({"gravity", "gravity", ParamKind::OnOff, "", 0, 0, 0, {}, "Gravity", "let the graft sag under gravity"},
                           &Parameters::gravity));
    t.push_back({{"gravity_direction", "", ParamKind::Vector3, "", 0, 0, 0, {}, "Gravity direction",
                  "gravity's direction in the model's axes (x y z), normalised; +y is up on the scans"},
                 [](const Parameters& p) {
                     return Json::array({p.gravityDirection.x(), p.gravityDirection.y(), p.gravityDirection.z()});
                 },
                 [](Parameters& p, const Json& v) {
                     const Vec3 d(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
                     if (d.norm() < 1e-12) throw ParameterError("gravity_direction must be a non-zero vector");
                     p.gravityDirection = d.normalized();
                 }});
    t.push_back(numberParameter({"density_kg_m3", "density", ParamKind::Number, "kg/m³", 0, 5000, 10, {}, "Fat density",
                             "density of the injected fat (hydrostatic load), about 900"},
                            &Parameters::densityKgM3));
    t.push_back(numberParameter({"stiffness_n_per_m", "stiffness", ParamKind::Number, "N/m", 1e-6, 1e9, 1, {}, "Stiffness",
                             "stiffness of every spring: higher spreads the graft wider and flatter"},
                            &Parameters::stiffnessNPerM));
    t.push_back(numberParameter({"damping", "damping", ParamKind::Number, "", 0, 1, 0.01, {}, "Damping",
                             "velocity damping of the PBD/XPBD solvers"},
                            &Parameters::damping));
    t.push_back(numberParameter({"tolerance", "tolerance", ParamKind::Number, "", 1e-14, 0.1, 0, {}, "Tolerance",
                             "the solve stops when the normalised residual is below this"},
                            &Parameters::tolerance));
    t.push_back(numberParameter({"time_budget_s", "time-budget-s", ParamKind::Number, "s", 0.01, 3600, 1, {}, "Time budget",
                             "the solver's time limit (the CLI exits 3 when it is reached)"},
                            &Parameters::timeBudgetS));
    t.push_back({{"max_iterations", "max-iterations", ParamKind::Integer, "", 1, 1e8, 1, {}, "Maximum iterations",
                  "the solver's iteration limit (the CLI exits 3 when it is reached)", ParamGroup::Advanced},
                 [](const Parameters& p) { return Json(p.maxIterations); },
                 [](Parameters& p, const Json& v) { p.maxIterations = static_cast<int>(v.get<long long>()); }});
    t.push_back(numberParameter({"target_edge_mm", "target-edge-mm", ParamKind::Number, "mm", 0.2, 100, 0.1, {}, "Refine to edge",
                             "edge length the region is refined to before simulating: smaller is smoother and slower",
                             ParamGroup::Region},
                            &Parameters::targetEdgeMm));
    t.push_back(numberParameter({"snap_tolerance_mm", "snap-tolerance-mm", ParamKind::Number, "mm", 0.001, 1000, 0.5, {},
                             "Snap tolerance", "farthest a marker may be from the surface", ParamGroup::Advanced},
                            &Parameters::snapToleranceMm));
    t.push_back(numberParameter({"tissue_thickness_mm", "tissue-thickness-mm", ParamKind::Number, "mm", 0.1, 100, 0.5, {},
                             "Tissue thickness", "tissue mass per area = 1000 kg/m³ × this", ParamGroup::Advanced},
                            &Parameters::tissueThicknessMm));
    t.push_back(numberParameter({"max_strain", "max-strain", ParamKind::Number, "", 0.01, 1e6, 0.1, {}, "Largest median strain",
                             "median spring strain (l-L)/L beyond which a run is infeasible", ParamGroup::Advanced},
                            &Parameters::maxStrain));
    t.push_back(numberParameter({"bending_stiffness_n_m", "bending-stiffness-n-m", ParamKind::Number, "N m", 0, 1, 0, {},
                             "Bending stiffness", "skin bending stiffness D = E t³/(12(1-ν²))", ParamGroup::Advanced},
                            &Parameters::bendingStiffnessNm));
    t.push_back(onOffParameter({"clamped_rim", "clamped-rim", ParamKind::OnOff, "", 0, 0, 0, {}, "Clamped rim",
                            "bending hinges across the rim to the unmoved skin", ParamGroup::Advanced},
                           &Parameters::clampedRim));
    t.push_back(twoChoiceParameter({"hydrostatic_load", "hydrostatic-load", ParamKind::Choice, "", 0, 0, 0, {"potential", "column"},
                                "Hydrostatic load", "the load as a potential, or the source system's column load",
                                ParamGroup::Advanced},
                               &Parameters::potentialLoad));
    t.push_back(onOffParameter({"deep_layer", "deep-layer", ParamKind::OnOff, "", 0, 0, 0, {}, "Deep layer",
                            "the one-sided foundation under the skin: it cannot sink (injections) or go deeper than the "
                            "tissue thickness (liposuction)",
                            ParamGroup::Advanced},
                           &Parameters::deepLayer));
    t.push_back(numberParameter({"deep_layer_stiffness_n_m3", "deep-layer-stiffness-n-m3", ParamKind::Number, "N/m³", 0, 1e13, 0,
                             {}, "Deep layer stiffness", "the deep layer's penalty stiffness", ParamGroup::Advanced},
                            &Parameters::deepLayerStiffnessNM3));
    t.push_back({{"outline", "outline", ParamKind::Choice, "", 0, 0, 0, {"smooth", "polygon"}, "Outline",
                  "the region's outline: a spline through the markers, or straight cuts (the source system)",
                  ParamGroup::Region},
                 [](const Parameters& p) { return Json(p.outline == geometry::OutlineShape::Smooth ? "smooth" : "polygon"); },
                 [](Parameters& p, const Json& v) {
                     p.outline = v.get<std::string>() == "smooth" ? geometry::OutlineShape::Smooth
                                                                  : geometry::OutlineShape::Polygon;
                 }});
    t.back().spec.choiceLabels = {"smooth (a spline through the markers)", "polygon (straight cuts)"};
    t.push_back(numberParameter({"feather_mm", "feather-mm", ParamKind::Number, "mm", 0, 30, 1, {}, "Feather band",
                             "band of skin outside the outline that moves with the graft (its outer edge fixed)",
                             ParamGroup::Region},
                            &Parameters::featherMm));
    return t;
}

}  // namespace

const sdk::ParameterTable<Parameters>& parameterTable() {
    static const sdk::ParameterTable<Parameters> table(fatGraftingParameters());
    return table;
}

}  // namespace planner::fat_grafting

#include "logic/parameters.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "planner/parse_number.h"

namespace planner::fat_grafting {
namespace {

double number(const Json& patch, const char* key, double lo, double hi, const char* unit) {
    const Json& v = patch.at(key);
    double x = 0;
    if (v.is_number()) {
        x = v.get<double>();
    } else if (v.is_string()) {  // the CLI passes every flag as a string: decimal, whole, finite
        try {
            return parseDecimal(v.get<std::string>(), key, lo, hi, unit);
        } catch (const NumberError& e) {
            throw ParameterError(e.what());
        }
    } else {
        throw ParameterError(std::string(key) + " must be a number");
    }
    if (!std::isfinite(x)) throw ParameterError(std::string(key) + " must be a finite number");
    if (x < lo || x > hi) {
        char text[200];
        std::snprintf(text, sizeof text, " must be between %g and %g%s%s (got %g)", lo, hi, *unit ? " " : "", unit, x);
        throw ParameterError(std::string(key) + text);
    }
    return x;
}

long long integer(const Json& patch, const char* key, long long lo, long long hi) {
    const Json& v = patch.at(key);
    if (v.is_string()) {
        try {
            return parseInteger(v.get<std::string>(), key, lo, hi);
        } catch (const NumberError& e) {
            throw ParameterError(e.what());
        }
    }
    if (!v.is_number_integer())
        throw ParameterError(std::string(key) + " must be a whole number between " + std::to_string(lo) + " and " +
                             std::to_string(hi));
    const bool huge = v.is_number_unsigned() &&
                      v.get<unsigned long long>() > static_cast<unsigned long long>(std::numeric_limits<long long>::max());
    const long long x = huge ? 0 : v.get<long long>();
    if (huge || x < lo || x > hi)
        throw ParameterError(std::string(key) + " must be between " + std::to_string(lo) + " and " + std::to_string(hi));
    return x;
}

bool onOff(const Json& v, const char* key) {
    if (v.is_boolean()) return v.get<bool>();
    if (v.is_string()) {
        const std::string s = v.get<std::string>();
        if (s == "on" || s == "true" || s == "1" || s == "yes") return true;
        if (s == "off" || s == "false" || s == "0" || s == "no") return false;
    }
    throw ParameterError(std::string(key) + " must be on or off");
}

}  // namespace

bool applyPreset(const std::string& name, Parameters& p) {
    if (name == "clinical") {
        p.solver = physics::SolverKind::Equilibrium;
        p.bendingStiffnessNm = 1.25e-4;
        p.clampedRim = true;
        p.potentialLoad = true;
        p.deepLayer = true;
        p.outline = geometry::OutlineShape::Smooth;
        p.featherMm = 10.0;
    } else if (name == "thesis") {
        p.solver = physics::SolverKind::PbdThesis;
        p.bendingStiffnessNm = 0.0;
        p.clampedRim = false;
        p.potentialLoad = false;
        p.deepLayer = false;
        p.outline = geometry::OutlineShape::Polygon;  // the source system's region: plane cuts, rim fixed at them
        p.featherMm = 0.0;
    } else {
        return false;
    }
    p.preset = name;
    return true;
}

Parameters applyParameters(const Parameters& base, const Json& patch) {
    if (!patch.is_object()) throw ParameterError("the parameters must be a JSON object");
    Parameters p = base;
    // The preset first, so that the other keys of the same patch refine it.
    if (patch.contains("preset")) {
        const Json& v = patch.at("preset");
        if (!v.is_string() || !applyPreset(v.get<std::string>(), p))
            throw ParameterError("preset must be \"clinical\" or \"thesis\"");
    }
    for (auto it = patch.begin(); it != patch.end(); ++it) {
        const std::string& key = it.key();
        const Json& v = it.value();
        if (key == "preset") {
            continue;
        } else if (key == "bending_stiffness_n_m") {
            p.bendingStiffnessNm = number(patch, "bending_stiffness_n_m", 0, 1, "N m");
        } else if (key == "clamped_rim") {
            p.clampedRim = onOff(v, "clamped_rim");
        } else if (key == "hydrostatic_load") {
            const std::string s = v.is_string() ? v.get<std::string>() : "";
            if (s == "potential") p.potentialLoad = true;
            else if (s == "column") p.potentialLoad = false;
            else throw ParameterError("hydrostatic_load must be \"potential\" or \"column\"");
        } else if (key == "deep_layer") {
            p.deepLayer = onOff(v, "deep_layer");
        } else if (key == "deep_layer_stiffness_n_m3") {
            p.deepLayerStiffnessNM3 = number(patch, "deep_layer_stiffness_n_m3", 0, 1e13, "N/m³");
        } else if (key == "volume_cm3") {
            p.volumeCm3 = number(patch, "volume_cm3", -5000, 5000, "cm³");
        } else if (key == "closing") {
            const std::string s = v.is_string() ? v.get<std::string>() : "";
            if (s == "fan") p.closing = geometry::Closing::Fan;
            else if (s == "double-layer") p.closing = geometry::Closing::DoubleLayer;
            else throw ParameterError("closing must be \"fan\" or \"double-layer\"");
        } else if (key == "solver") {
            const std::string s = v.is_string() ? v.get<std::string>() : "";
            if (!physics::parseSolverKind(s, p.solver))
                throw ParameterError("solver must be \"pbd-thesis\", \"xpbd\" or \"equilibrium\"");
        } else if (key == "gravity") {
            p.gravity = onOff(v, "gravity");
        } else if (key == "gravity_direction") {
            if (!v.is_array() || v.size() != 3) throw ParameterError("gravity_direction must be [x, y, z]");
            Vec3 d;
            for (int k = 0; k < 3; ++k) {
                if (!v[k].is_number()) throw ParameterError("gravity_direction must be three numbers");
                d[k] = v[k].get<double>();
            }
            if (!d.allFinite() || d.norm() < 1e-12) throw ParameterError("gravity_direction must be a non-zero vector");
            p.gravityDirection = d.normalized();
        } else if (key == "density_kg_m3") {
            p.densityKgM3 = number(patch, "density_kg_m3", 0, 5000, "kg/m³");
        } else if (key == "stiffness_n_per_m") {
            p.stiffnessNPerM = number(patch, "stiffness_n_per_m", 1e-6, 1e9, "N/m");
            if (p.stiffnessNPerM <= 0) throw ParameterError("stiffness_n_per_m must be positive");
        } else if (key == "damping") {
            p.damping = number(patch, "damping", 0, 1, "");
        } else if (key == "tolerance") {
            p.tolerance = number(patch, "tolerance", 1e-14, 1e-1, "");
        } else if (key == "time_budget_s") {
            p.timeBudgetS = number(patch, "time_budget_s", 0.01, 3600, "s");
        } else if (key == "max_iterations") {
            p.maxIterations = static_cast<int>(integer(patch, "max_iterations", 1, 100000000));
        } else if (key == "target_edge_mm") {
            p.targetEdgeMm = number(patch, "target_edge_mm", 0.2, 100, "mm");
        } else if (key == "tissue_thickness_mm") {
            p.tissueThicknessMm = number(patch, "tissue_thickness_mm", 0.1, 100, "mm");
        } else if (key == "max_strain") {
            p.maxStrain = number(patch, "max_strain", 0.01, 1e6, "");
        } else if (key == "snap_tolerance_mm") {
            p.snapToleranceMm = number(patch, "snap_tolerance_mm", 0.001, 1000, "mm");
        } else if (key == "outline") {
            const std::string s = v.is_string() ? v.get<std::string>() : "";
            if (s == "smooth") p.outline = geometry::OutlineShape::Smooth;
            else if (s == "polygon") p.outline = geometry::OutlineShape::Polygon;
            else throw ParameterError("outline must be \"smooth\" or \"polygon\"");
        } else if (key == "feather_mm") {
            p.featherMm = number(patch, "feather_mm", 0, 30, "mm");
        } else {
            throw ParameterError("unknown parameter \"" + key + "\"");
        }
    }
    return p;
}

Json toJson(const Parameters& p) {
    return Json{{"volume_cm3", p.volumeCm3},
                {"closing", p.closing == geometry::Closing::Fan ? "fan" : "double-layer"},
                {"solver", physics::solverName(p.solver)},
                {"gravity", p.gravity},
                {"gravity_direction", {p.gravityDirection.x(), p.gravityDirection.y(), p.gravityDirection.z()}},
                {"density_kg_m3", p.densityKgM3},
                {"stiffness_n_per_m", p.stiffnessNPerM},
                {"damping", p.damping},
                {"tolerance", p.tolerance},
                {"time_budget_s", p.timeBudgetS},
                {"max_iterations", p.maxIterations},
                {"target_edge_mm", p.targetEdgeMm},
                {"tissue_thickness_mm", p.tissueThicknessMm},
                {"snap_tolerance_mm", p.snapToleranceMm},
                {"max_strain", p.maxStrain},
                {"preset", p.preset},
                {"bending_stiffness_n_m", p.bendingStiffnessNm},
                {"clamped_rim", p.clampedRim},
                {"hydrostatic_load", p.potentialLoad ? "potential" : "column"},
                {"deep_layer", p.deepLayer},
                {"deep_layer_stiffness_n_m3", p.deepLayerStiffnessNM3},
                {"outline", p.outline == geometry::OutlineShape::Smooth ? "smooth" : "polygon"},
                {"feather_mm", p.featherMm}};
}

bool regionParametersDiffer(const Parameters& a, const Parameters& b) {
    return a.targetEdgeMm != b.targetEdgeMm || a.outline != b.outline || a.featherMm != b.featherMm;
}

Json parameterSchema() {
    return Json{{"volume_cm3", "number, cm³, -5000..5000 (negative = liposuction), default 10"},
                {"closing", "\"fan\" | \"double-layer\", default fan"},
                {"solver", "\"pbd-thesis\" | \"xpbd\" | \"equilibrium\", default equilibrium"},
                {"gravity", "on | off (boolean or string), default on"},
                {"gravity_direction", "[x, y, z] in the model frame, default [0, -1, 0]"},
                {"density_kg_m3", "number, kg/m³ of the injected fat (hydrostatic load), default 900"},
                {"stiffness_n_per_m", "number, N/m per spring, default 50"},
                {"damping", "number in [0, 1], PBD/XPBD velocity damping, default 0.05"},
                {"tolerance", "normalised residual, default 1e-8"},
                {"time_budget_s", "seconds, default 30"},
                {"max_iterations", "default 100000"},
                {"target_edge_mm", "mm, region refinement, default 1.5 (changing it needs region.confirm again)"},
                {"tissue_thickness_mm", "mm, tissue mass per area = 1000 kg/m³ × thickness, default 10"},
                {"snap_tolerance_mm", "mm, farthest a marker may be from the surface, default 5"},
                {"max_strain", "median spring strain (l-L)/L beyond which a run is infeasible, default 1.0"},
                {"preset", "\"clinical\" (default: bending, clamped rim, deep layer, potential load, equilibrium) | "
                           "\"thesis\" (the source system: membrane, fixed rim, column load, pbd-thesis); applied "
                           "before the other keys of the same request"},
                {"bending_stiffness_n_m", "advanced: skin bending stiffness D = E t³/(12(1-ν²)), N m, 0..1, default 1.25e-4"},
                {"clamped_rim", "advanced: on | off, bending hinges across the rim to the unmoved skin, default on"},
                {"hydrostatic_load", "advanced: \"potential\" | \"column\" (the source system's), default potential"},
                {"deep_layer", "advanced: on | off, skin cannot sink (injections) or go deeper than the tissue "
                               "thickness (liposuction), default on"},
                {"deep_layer_stiffness_n_m3", "advanced: N/m³, the deep layer's penalty stiffness, default 1e9"},
                {"outline", "\"smooth\" (a spline through the markers) | \"polygon\" (straight paths, the source "
                            "system), default smooth (changing it needs region.confirm again)"},
                {"feather_mm", "mm, band of skin outside the outline that moves with the graft (its outer edge "
                               "fixed), 0..30, default 10 (changing it needs region.confirm again)"}};

}

}  // namespace planner::fat_grafting

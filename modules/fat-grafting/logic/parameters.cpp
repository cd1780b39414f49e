#include "logic/parameters.h"

#include "logic/parameter_table.h"

namespace planner::fat_grafting {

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

Parameters applyParameters(const Parameters& base, const Json& patch) { return parameterTable().apply(base, patch); }

Json toJson(const Parameters& p) { return parameterTable().toJson(p); }

bool regionParametersDiffer(const Parameters& a, const Parameters& b) {
    return parameterTable().differIn(sdk::ParamGroup::Region, a, b);
}

Json parameterSchema() { return parameterTable().schema(); }

}  // namespace planner::fat_grafting

#include "tmpl_module_parameters.h"

#include <vector>

namespace planner::tmpl_module {
namespace {

std::vector<sdk::Parameter<Parameters>> tmplModuleParameters() {
    std::vector<sdk::Parameter<Parameters>> t;
    // The key, flag, kind, unit, min, max, step, choices, label, help.
    t.push_back({{"scale", "scale", sdk::ParamKind::Number, "", 0, 100, 0.5, {}, "Scale", "what compute multiplies x by"},
                 [](const Parameters& p) { return Json(p.scale); },
                 [](Parameters& p, const Json& v) { p.scale = v.get<double>(); }});
    return t;
}

}  // namespace

const sdk::ParameterTable<Parameters>& parameterTable() {
    static const sdk::ParameterTable<Parameters> table(tmplModuleParameters());
    return table;
}

}  // namespace planner::tmpl_module

#pragma once
// The comparison's parameters; their keys, units, ranges and help are in logic/parameter_table.cpp.
#include "logic/compare_job.h"
#include "planner/json.h"

namespace planner::compare {

struct Parameters {
    Align align = Align::Icp;
    bool mirror = false;
    bool mirrorFromLandmarks = false;  // "mirror_plane": "landmarks" (pairs) or "automatic" (ICP)
    double injectedCm3 = 0.0;      // 0: no follow-up
    double keepFraction = 0.9;
    double excludeMarginMm = 20.0;  // compare_job.h says why
    double rangeMm = 0.0;          // 0: automatic
    int maxIterations = 60;
};

// {key: {kind, unit, min, max, default, label, help, group, ...}}: the params.set entry of commands().
Json parameterSchema();
Json toJson(const Parameters& p);
// `p` with the keys of `changes` applied; values may be numbers or decimal strings (the CLI's).
// Throws sdk::ParameterError (a std::invalid_argument) "KEY must ..." for a value out of range
// and "unknown parameter ..." for an unknown key. All three come from logic/parameter_table.h.
Parameters applyParameters(Parameters p, const Json& changes);

}  // namespace planner::compare

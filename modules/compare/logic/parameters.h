#pragma once
// The comparison's parameters, each with its unit, range and default (parameterSchema()).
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

// {key: {unit, min, max, default, description}}
Json parameterSchema();
Json toJson(const Parameters& p);
// `p` with the keys of `changes` applied; values may be numbers or decimal strings (the CLI's).
// Throws std::invalid_argument "KEY must ..." for an unknown key or a value out of range.
Parameters applyParameters(Parameters p, const Json& changes);

}  // namespace planner::compare

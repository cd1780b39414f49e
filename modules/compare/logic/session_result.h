#pragma once
// A comparison's result as a saved session holds it, so that a reopened session shows the same
// map and numbers without computing anything again: the result model itself (B aligned into A's
// frame) is one of the session's models; beside it the module keeps
//   {"model_id", "report", "distance_mm": [#V numbers], "uncovered": [vertex indices],
//    "inside_outline": [vertex indices]}
// (doubles written with 17 digits: a restored export is the same bytes as the first one).
#include <string>

#include "logic/compare_job.h"
#include "planner/json.h"

namespace planner::compare {

Json resultToSession(const CompareResult& result, const std::string& resultModelId);
// The result on `resultMeshDm` (the stored result model). Throws std::invalid_argument when the
// saved values do not fit that mesh (another vertex count, an index out of range, no report).
CompareResult resultFromSession(const Json& saved, const TriMesh& resultMeshDm);

}  // namespace planner::compare

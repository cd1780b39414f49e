#include "logic/session_result.h"

#include <cmath>
#include <stdexcept>

namespace planner::compare {
namespace {

Json indicesWhere(const std::vector<char>& flags, bool value) {
    Json out = Json::array();
    for (size_t i = 0; i < flags.size(); ++i)
        if (static_cast<bool>(flags[i]) == value) out.push_back(i);
    return out;
}

std::vector<char> flagsAt(const Json& indices, size_t count, char at, const char* what) {
    if (!indices.is_array()) throw std::invalid_argument(std::string("its \"") + what + "\" is not a list of vertices");
    std::vector<char> flags(count, static_cast<char>(!at));
    for (const Json& i : indices) {
        if (!i.is_number_unsigned() || i.get<size_t>() >= count)
            throw std::invalid_argument(std::string("its \"") + what + "\" names a vertex the result does not have");
        flags[i.get<size_t>()] = at;
    }
    return flags;
}

}  // namespace

Json resultToSession(const CompareResult& result, const std::string& resultModelId) {
    return Json{{"model_id", resultModelId},
                {"report", result.report},
                {"distance_mm", result.distanceMm},
                {"uncovered", indicesWhere(result.covered, false)},
                {"inside_outline", indicesWhere(result.inside, true)}};
}

CompareResult resultFromSession(const Json& saved, const TriMesh& resultMeshDm) {
    if (!saved.is_object()) throw std::invalid_argument("it is not an object");
    const size_t count = static_cast<size_t>(resultMeshDm.V.rows());
    const Json& d = saved.value("distance_mm", Json()).is_array() ? saved["distance_mm"] : Json::array();
    if (d.size() != count || count == 0)
        throw std::invalid_argument("it has " + std::to_string(d.size()) + " distances for a model of " + std::to_string(count) +
                                    " vertices");
    CompareResult r;
    r.distanceMm.reserve(count);
    for (const Json& x : d) {
        if (!x.is_number() || !std::isfinite(x.get<double>())) throw std::invalid_argument("a distance is not a finite number");
        r.distanceMm.push_back(x.get<double>());
    }
    r.covered = flagsAt(saved.value("uncovered", Json::array()), count, 0, "uncovered");
    r.inside = flagsAt(saved.value("inside_outline", Json::array()), count, 1, "inside_outline");
    const Json report = saved.value("report", Json());
    if (!report.is_object() || !report.contains("distance") || !report["distance"].contains("colour_range_mm"))
        throw std::invalid_argument("it has no report");
    r.report = report;
    r.converged = report.value("converged", true);
    r.bAlignedDm = resultMeshDm;
    return r;
}

}  // namespace planner::compare

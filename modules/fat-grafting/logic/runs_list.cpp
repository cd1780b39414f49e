#include "logic/runs_list.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "planner/sdk/view_events.h"

namespace planner::fat_grafting {
namespace {

Json numberOrNull(const Json& object, const char* key) {
    const Json v = object.is_object() ? object.value(key, Json()) : Json();
    return v.is_number() || v.is_boolean() || v.is_string() ? v : Json();
}

// The smallest range the views are given: a run that moved nothing still gets a legend.
constexpr double kMinRangeMm = 1e-3;

}  // namespace

Json runNumbers(const Json& report) {
    const Json params = report.is_object() ? report.value("parameters", Json::object()) : Json::object();
    Json out = Json::object();
    out["volume_cm3"] = numberOrNull(report, "requested_cm3");
    out["injected_cm3"] = numberOrNull(report, "injected_cm3");
    out["preset"] = numberOrNull(params, "preset");
    out["solver"] = numberOrNull(report, "solver");
    out["stiffness_n_per_m"] = numberOrNull(params, "stiffness_n_per_m");
    out["max_displacement_mm"] = numberOrNull(report, "max_displacement_mm");
    out["volume_before_cm3"] = numberOrNull(report, "volume_before_cm3");
    out["volume_after_cm3"] = numberOrNull(report, "volume_after_cm3");
    out["converged"] = numberOrNull(report, "converged");
    out["iterations"] = numberOrNull(report, "iterations");
    out["seconds"] = numberOrNull(report, "seconds");
    return out;
}

std::string regionKey(const Json& markers, const Json& parameters) {
    const Json p = parameters.is_object() ? parameters : Json::object();
    return Json{{"markers", markers},
                {"target_edge_mm", p.value("target_edge_mm", Json())},
                {"outline", p.value("outline", Json())},
                {"feather_mm", p.value("feather_mm", Json())}}
        .dump();
}

void RunsList::setRegion(const std::string& key) {
    if (key == region_) return;
    clear();
    region_ = key;
}

void RunsList::add(Run run) {
    for (Run& r : runs_)
        if (r.resultModelId == run.resultModelId) {
            r = std::move(run);
            return;
        }
    runs_.push_back(std::move(run));
}

bool RunsList::keepOnly(const std::function<bool(const std::string&)>& exists) {
    const auto before = runs_.size();
    runs_.erase(std::remove_if(runs_.begin(), runs_.end(), [&](const Run& r) { return !exists(r.resultModelId); }), runs_.end());
    if (runs_.size() == before) return false;
    // A comparison of fewer than two runs is no comparison.
    compared_.erase(std::remove_if(compared_.begin(), compared_.end(), [&](const std::string& id) { return !find(id); }),
                    compared_.end());
    if (compared_.size() < 2) compared_.clear();
    return true;
}

void RunsList::clear() {
    runs_.clear();
    compared_.clear();
}

const Run* RunsList::find(const std::string& id) const {
    for (const Run& r : runs_)
        if (r.resultModelId == id) return &r;
    return nullptr;
}

void RunsList::setCompared(const std::vector<std::string>& ids) {
    std::vector<std::string> unique;
    for (const std::string& id : ids) {
        const Run* r = find(id);
        if (!r) throw std::invalid_argument("\"" + id + "\" is not a run of this region");
        if (!r->signedDisplacementMm)
            throw std::invalid_argument("the run \"" + r->name + "\" has no displacements to show (run it again)");
        if (std::find(unique.begin(), unique.end(), id) == unique.end()) unique.push_back(id);
    }
    if (unique.size() < 2) throw std::invalid_argument("tick two or more runs to compare them");
    compared_ = std::move(unique);
}

Json RunsList::stateJson() const {
    Json out = Json::array();
    for (const Run& r : runs_)
        out.push_back({{"result_model_id", r.resultModelId},
                       {"name", r.name},
                       {"run", r.run},
                       {"parameters", r.parameters},
                       {"numbers", r.numbers},
                       {"compared", std::find(compared_.begin(), compared_.end(), r.resultModelId) != compared_.end()}});
    return out;
}

Json RunsList::sessionJson() const {
    Json runs = Json::array();
    for (const Run& r : runs_)
        runs.push_back({{"result_model_id", r.resultModelId}, {"name", r.name}, {"run", r.run},
                        {"parameters", r.parameters}, {"numbers", r.numbers}});
    return Json{{"region", region_}, {"runs", runs}};
}

RunsList RunsList::fromSessionJson(const Json& saved) {
    RunsList list;
    if (saved.is_null()) return list;
    if (!saved.is_object() || !saved.value("runs", Json::array()).is_array())
        throw std::invalid_argument("the session's runs must be {region, runs: [...]}");
    list.region_ = saved.value("region", Json("")).is_string() ? saved.value("region", std::string()) : std::string();
    for (const Json& r : saved.value("runs", Json::array())) {
        if (!r.is_object() || !r.value("result_model_id", Json()).is_string())
            throw std::invalid_argument("a session's run needs its result_model_id");
        Run run;
        run.resultModelId = r["result_model_id"].get<std::string>();
        run.name = r.value("name", Json("")).is_string() ? r.value("name", std::string()) : std::string();
        run.run = r.value("run", Json(0)).is_number_integer() ? r.value("run", 0) : 0;
        run.parameters = r.value("parameters", Json::object());
        run.numbers = r.value("numbers", Json::object());
        list.add(std::move(run));
    }
    return list;
}

double sharedRangeMm(const RunsList& list, const std::vector<std::string>& ids) {
    double range = 0.0;
    for (const std::string& id : ids)
        if (const Run* r = list.find(id); r && r->signedDisplacementMm)
            for (double d : *r->signedDisplacementMm)
                if (std::isfinite(d)) range = std::max(range, std::abs(d));
    return range;
}

Json compareViewEvent(const RunsList& list) {
    const std::vector<std::string>& ids = list.compared();
    const double range = std::max(kMinRangeMm, sharedRangeMm(list, ids));
    sdk::ViewShow show;
    show.modelIds = ids;
    show.compare = true;
    for (const std::string& id : ids) {
        const Run* r = list.find(id);
        if (!r || !r->signedDisplacementMm) continue;
        sdk::VertexScalars s;
        s.modelId = id;
        s.name = "displacement_mm";
        s.values = *r->signedDisplacementMm;
        s.diverging = true;
        s.negative = "inward";
        s.positive = "outward";
        s.range = std::make_pair(-range, range);  // one colour is one displacement in every view
        show.scalars.push_back(std::move(s));
    }
    return sdk::toJson(show);
}

}  // namespace planner::fat_grafting

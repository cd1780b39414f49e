#pragma once
// Step 4's runs of one region: every simulation the surgeon kept on the current region, with
// the parameters it ran with and its numbers, so that two or more can be compared side by side
// (linked views, one colour range) and their numbers read in one table. No GUI: the panel shows
// `stateJson()` as a table, the host draws `compareViewEvent`.
//
// A run is its result model in the host's store; a run whose model was deleted leaves the list
// (keepOnly). The runs belong to one region (its markers and the parameters that build it):
// another region starts a new list.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planner/json.h"

namespace planner::fat_grafting {

struct Run {
    std::string resultModelId;
    std::string name;  // the result model's name ("<model> + 8 cm³ · run 2 · 14:05")
    int run = 0;       // its number among the results of the model
    Json parameters = Json::object();  // toJson(Parameters) the run was solved with
    Json numbers = Json::object();     // runNumbers(report)
    // Per vertex of the result model (#V): signed displacement in mm (+ outward). What its view
    // colours; null when not known (a session whose run could not be matched to the region).
    std::shared_ptr<const std::vector<double>> signedDisplacementMm;
};

// The table's columns from a run's report (buildResult's): volume_cm3 (requested), injected_cm3,
// preset, solver, stiffness_n_per_m, max_displacement_mm, volume_before_cm3, volume_after_cm3,
// converged, iterations, seconds. A number the report lacks is null.
Json runNumbers(const Json& report);

// The region a run belongs to, as a string that is equal for equal regions: the markers
// ([{label, position}] dm) and the parameters that change the region (target_edge_mm, outline,
// feather_mm) of `parameters` (toJson(Parameters)).
std::string regionKey(const Json& markers, const Json& parameters);

class RunsList {
public:
    // Another region: the list is emptied when `key` differs from the one its runs belong to.
    void setRegion(const std::string& key);
    const std::string& region() const { return region_; }
    // A new run, last; a run with the same result model replaces it in place.
    void add(Run run);
    // Drops the runs whose result model `exists` says is gone; true if any was dropped. The
    // compared ones go with them.
    bool keepOnly(const std::function<bool(const std::string& resultModelId)>& exists);
    void clear();

    const std::vector<Run>& runs() const { return runs_; }
    const Run* find(const std::string& resultModelId) const;

    // The runs shown side by side; throws std::invalid_argument unless there are two or more,
    // each one of this list (said by id), with displacements known.
    void setCompared(const std::vector<std::string>& ids);
    void endCompare() { compared_.clear(); }
    const std::vector<std::string>& compared() const { return compared_; }

    // [{result_model_id, name, run, parameters, numbers, compared}] for the panel's table.
    Json stateJson() const;
    // What a session keeps: {region, runs: [{result_model_id, name, run, parameters, numbers}]}
    // (the displacements are computed again from the models when it is reopened).
    Json sessionJson() const;
    // The runs of sessionJson without displacements (throws std::invalid_argument when malformed).
    static RunsList fromSessionJson(const Json& saved);

private:
    std::string region_;
    std::vector<Run> runs_;
    std::vector<std::string> compared_;
};

// The colour range every compared view shares: the largest |signed displacement| (mm) over the
// runs `ids` of `list` (0 when none moved). Symmetric: the views go from -range to +range.
double sharedRangeMm(const RunsList& list, const std::vector<std::string>& ids);

// The host's event for the compared runs: one linked viewport per run (a shared camera), each
// coloured by its signed displacement on the diverging map with the ONE range [-r, r] of
// sharedRangeMm, a legend, each labelled with its run's name. This is the only place that builds
// it (an sdk::ViewShow with one VertexScalars a model).
Json compareViewEvent(const RunsList& list);

}  // namespace planner::fat_grafting

#pragma once
// The compare module's logic: four steps (models; outline and landmarks; parameters and run;
// results and export), their commands and the worker. No GUI: the panel, the CLI and the tests
// all drive it through call(method, args).
//
// Threads: every public function is main-thread only. The job runs on the logic's own worker;
// its progress goes out as events from there, its end comes back by LogicHost::runOnMainThread,
// where the result model is added to the store.
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "logic/compare_job.h"
#include "logic/parameters.h"
#include "planner/json.h"
#include "planner/sdk/logic_host.h"
#include "planner/sdk/module_state.h"
#include "planner/sdk/worker.h"

namespace planner::compare {

// The module kit of the SDK (one implementation for every module).
using sdk::LogicHost;
using sdk::Worker;

// A failure the user reads: the SDK\'s, whose message the glue replies as the command\'s error.
using UserError = sdk::CommandError;

class CompareLogic {
public:
    static constexpr const char* kModuleId = "compare";  // the module this logic is
    explicit CompareLogic(LogicHost& host);
    ~CompareLogic();  // cancels a running job and joins the worker
    CompareLogic(const CompareLogic&) = delete;
    CompareLogic& operator=(const CompareLogic&) = delete;

    Json commands() const;
    // Throws UserError with a readable message.
    Json call(const std::string& method, const Json& args);
    Json stateJson() const;  // the `state` command's answer: toJson(moduleState())
    sdk::ModuleState moduleState() const;
    bool busy() const { return busy_; }

private:
    struct Outcome {
        bool cancelled = false;
        std::string error;
        std::shared_ptr<CompareResult> result;
    };
    struct Picked {
        std::string id, name;
        Json metadata;
    };

    Json select(const Json& args);
    Json pointsCommand(const std::string& method, const Json& args);
    Json start();
    Json cancel();
    Json exportResult(const Json& args);
    Json saveSession() const;
    Json loadSession(const Json& args);
    void requireIdle(const char* what) const;
    void finishJob(Outcome outcome);  // worker thread
    void onJobFinished();             // main thread
    void postState();
    void postOverlay();
    void postPickMode();
    void postResultView();  // view.show: A and the result, coloured by the distances
    void dropResult();

    LogicHost& host_;
    std::shared_ptr<int> alive_ = std::make_shared<int>(0);  // guards tasks queued for the main thread
    int step_ = 1;
    std::optional<Picked> a_, b_;
    Json inputFiles_ = Json::object();  // {markers, landmarks_a, landmarks_b: {path, sha256}} of loaded points
    std::vector<Vec3> outline_;                 // dm, on A
    std::vector<Vec3> landmarksA_, landmarksB_; // dm
    Parameters params_;
    std::shared_ptr<const CompareResult> result_;
    std::string resultModelId_;
    std::string pickModelId_;
    std::string lastError_;
    bool busy_ = false;

    mutable std::mutex jobMutex_;  // outcome_ and progress_
    Outcome outcome_;
    Json progress_;
    Worker worker_;  // last: nothing it touches may be destroyed before it joins
};

}  // namespace planner::compare

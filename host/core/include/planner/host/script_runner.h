#pragma once
// Runs a script of module commands (the format is in docs/WRITING_A_MODULE.md): the same
// commands a panel sends, in order, waiting for the module's events between them.
#include <functional>
#include <map>
#include <string>

#include "planner/host/model_store.h"
#include "planner/host/module_instance.h"
#include "planner/host/script_file.h"
#include "planner/json.h"

namespace planner::host {

struct ScriptOutcome {
    bool ok = false;
    std::string message;  // the first failure, for a person
    Json printed = Json::array();  // results of the steps marked "print"
    // What planner-cli exits with. A module sets it by an "exit_code" (1..125) and "exit_reason"
    // in a printed result (the run went on: e.g. a result written but not converged) or in the
    // event that failed a wait_for; a failure without one is 1.
    int exitCode = 0;
    std::string exitReason;
};

class ScriptRunner {
public:
    // `pump` runs queued main-thread work, waiting at most the given seconds for some.
    ScriptRunner(ModuleInstance& module, ModelStore& store, std::function<void(double)> pump);
    ~ScriptRunner();
    // main thread. `print` receives each printed result as soon as its step is done.
    ScriptOutcome run(const Json& steps, const std::function<void(const Json&)>& print = {});

private:
    Json substitute(const Json& value) const;
    bool step(const Json& s, ScriptOutcome& outcome, const std::function<void(const Json&)>& print);
    bool waitFor(const Json& s, ScriptOutcome& outcome);

    ModuleInstance& module_;
    ModelStore& store_;
    std::function<void(double)> pump_;
    std::map<std::string, Json> vars_;
    std::vector<Json> events_;  // received and not yet consumed by a wait_for
    int token_ = 0;
};

// Loads a mesh file into the store as the CLI and the GUI do (metadata.source records the path,
// unit and scale, so exports can go back to the file's frame). Throws with a readable message.
std::string loadModelFile(ModelStore& store, const std::string& path, const std::string& unit, double scale);

}  // namespace planner::host

#pragma once
// The host of one run of a module's logic inside the Python process: an in-memory model store
// (decimetres), the main-thread queue and the events. "Main thread" is the Python thread that
// runs the call; the logic's own worker runs the solve. No Python here: the waits run with the
// GIL released, and `interrupted` (polled every 0.1 s) stops them.
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "planner/json.h"
#include "planner/sdk/logic_host.h"

namespace planner::python {

class EmbeddedHost final : public sdk::LogicHost {
public:
    using InterruptCheck = std::function<bool()>;

    // main thread
    const sdk::Model& model(const std::string& id) const;
    // Runs the queued main-thread work until an event of `type` arrives and returns it. An
    // "error" event first throws InputError with its message, as planner-cli's wait_for fails;
    // `interrupted()` returning true throws python::Interrupted.
    Json waitFor(const std::string& type, const InterruptCheck& interrupted);
    // Before a command: the events so far are no longer waited for (planner-cli's script runner
    // clears them at each call).
    void skipEvents();
    // Every event received so far, in order (waitFor keeps them).
    const std::vector<Json>& events() const { return events_; }
    // The warnings the logic logged (any thread), for Python's warnings.
    std::vector<std::string> warnings() const;

    // sdk::LogicHost
    void postEvent(const Json& event) override;
    void runOnMainThread(std::function<void()> task) override;
    std::vector<sdk::ModelInfo> listModels() override;
    std::optional<sdk::Model> getModel(const std::string& id) override;
    std::string addModel(const std::string& name, const TriMesh& mesh, const Json& metadata) override;
    void logWarning(const std::string& message) override;

private:
    void pump(double maxSeconds);

    mutable std::mutex mutex_;  // tasks_, incoming_, warnings_
    std::condition_variable cv_;
    std::deque<std::function<void()>> tasks_;
    std::vector<Json> incoming_;
    std::vector<std::string> warnings_;

    std::vector<Json> events_;          // main thread
    std::size_t consumed_ = 0;          // events_ before this were seen by a waitFor
    std::map<std::string, sdk::Model> models_;
    std::map<std::string, std::string> names_;
    int nextId_ = 1;
};

}  // namespace planner::python

#pragma once
// What the logic needs from its host: the module SDK's services, behind an interface so that
// tests drive the logic with a fake host and a main-thread queue they pump themselves.
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "planner/json.h"
#include "planner/mesh.h"
#include "planner/sdk/host.h"

namespace planner::compare {

class LogicHost {
public:
    virtual ~LogicHost() = default;
    // any thread; never blocks.
    virtual void postEvent(const Json& event) = 0;
    // any thread: run `task` later on the main thread, in order.
    virtual void runOnMainThread(std::function<void()> task) = 0;
    // main thread only: the model store (decimetres).
    virtual std::vector<sdk::ModelInfo> listModels() = 0;
    virtual std::optional<sdk::Model> getModel(const std::string& id) = 0;
    // Throws std::runtime_error with the store's reason.
    virtual std::string addModel(const std::string& name, const TriMesh& mesh, const Json& metadata) = 0;
    // any thread: a line for the log (the details of an internal error); stderr by default.
    virtual void logError(const std::string& message);
    // any thread: a warning for the log (also in the report); stderr by default.
    virtual void logWarning(const std::string& message);
};

inline void LogicHost::logWarning(const std::string& message) {
    std::cerr << "[warning] compare: " << message << "\n";
}
inline void LogicHost::logError(const std::string& message) { std::cerr << "[error] compare: " << message << "\n"; }

}  // namespace planner::compare

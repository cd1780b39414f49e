#pragma once
// The C++ face of what the host hands a module (PlannerHostV1 and its model store).
#include <optional>
#include <string>
#include <vector>

#include "planner/abi/module_abi.h"
#include "planner/export.h"
#include "planner/json.h"
#include "planner/mesh.h"

namespace planner::sdk {

enum class LogLevel { Debug = PLANNER_LOG_DEBUG, Info = PLANNER_LOG_INFO, Warning = PLANNER_LOG_WARNING, Error = PLANNER_LOG_ERROR };

struct ModelInfo {
    std::string id;
    std::string name;
    long long vertexCount = 0;
    long long triangleCount = 0;
    Json metadata;
};

struct Model {
    std::string id;
    TriMesh mesh;  // decimetres
    Json metadata;
};

class PLANNER_API Host {
public:
    explicit Host(const PlannerHostV1* host);

    // any thread.
    void log(LogLevel level, const std::string& message) const;
    // any thread. `event` is an object with at least "type".
    void postEvent(const Json& event) const;
    // any thread. The module's on_main_thread follows soon on the main thread.
    void requestMainThread() const;

    // main thread only: the model store.
    std::vector<ModelInfo> listModels() const;
    std::optional<Model> getModel(const std::string& id) const;
    // Throws std::runtime_error with the host's reason if the store refuses.
    std::string addModel(const std::string& name, const TriMesh& mesh, const Json& metadata) const;
    bool removeModel(const std::string& id) const;

private:
    const PlannerHostV1* host_;
    const PlannerModelStoreV1* store_;
};

}  // namespace planner::sdk

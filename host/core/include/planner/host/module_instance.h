#pragma once
// One live module: the host services handed to it, and its commands.
#include <functional>
#include <memory>
#include <string>

#include "planner/host/event_loop.h"
#include "planner/host/model_store.h"
#include "planner/host/module_library.h"
#include "planner/json.h"

namespace planner::host {

struct CallResult {
    bool ok = false;
    Json value;  // the result, or {"error": message}
};

class ModuleInstance {
public:
    using EventListener = std::function<void(const Json& event)>;  // main thread
    using LogListener = std::function<void(int level, const std::string& message)>;  // any thread

    // main thread. Throws std::runtime_error with the reason if create fails.
    ModuleInstance(std::shared_ptr<ModuleLibrary> library, ModelStore& store, MainThreadQueue& mainThread,
                   LogListener log = {});
    ~ModuleInstance();  // main thread; destroys the module (which joins its threads)
    ModuleInstance(const ModuleInstance&) = delete;
    ModuleInstance& operator=(const ModuleInstance&) = delete;

    const ModuleDescriptor& descriptor() const;
    // main thread.
    CallResult call(const std::string& method, const Json& args);
    Json commands();
    // main thread. Every event the module posts, delivered on the main thread. Returns a token.
    int subscribe(EventListener listener);
    void unsubscribe(int token);

private:
    struct Bridge;  // the C callbacks; outlives queued tasks through shared ownership
    std::shared_ptr<Bridge> bridge_;
    std::shared_ptr<ModuleLibrary> library_;
    void* instance_ = nullptr;
    const PlannerCommandsV1* commands_ = nullptr;
};

}  // namespace planner::host

#pragma once
// What a module's logic needs from its host: the SDK's services, behind an interface so that
// tests drive the logic with a fake host and a main-thread queue they pump themselves (3D
// Slicer's split: the logic knows no GUI and no ABI).
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "planner/json.h"
#include "planner/mesh.h"
#include "planner/sdk/host.h"
#include "planner/sdk/module.h"

namespace planner::sdk {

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

inline void LogicHost::logWarning(const std::string& message) { std::cerr << "[warning] " << message << "\n"; }
inline void LogicHost::logError(const std::string& message) { std::cerr << "[error] " << message << "\n"; }

// A module whose commands are a Logic's (constructed with the LogicHost it runs on): the
// LogicHost over the SDK's host, so a module's library file is its descriptor only
// (`PLANNER_MODULE(LogicModule<MyLogic>, ...)` through an alias).
// Logic: `static constexpr const char* kModuleId`, commands() const -> Json, call(method, args)
// -> Json (throws std::runtime_error with a readable message, which the SDK's glue replies as
// the command's error).
// final, and not to be derived from: the logic's worker calls the LogicHost's virtual functions
// until logic_ is destroyed (it joins), and a derived class's destructor would rewrite the
// object's vtable pointer before that (a data race ThreadSanitizer reports).
template <class Logic>
class LogicModule final : public Module, private LogicHost {
public:
    static constexpr const char* kId = Logic::kModuleId;
    explicit LogicModule(Host host) : Module(std::move(host)), logic_(*this) {}
    Json commands() const override { return logic_.commands(); }
    Json call(const std::string& method, const Json& args) override { return logic_.call(method, args); }

private:
    void postEvent(const Json& event) override { host().postEvent(event); }
    void runOnMainThread(std::function<void()> task) override { Module::runOnMainThread(std::move(task)); }
    std::vector<ModelInfo> listModels() override { return host().listModels(); }
    std::optional<Model> getModel(const std::string& id) override { return host().getModel(id); }
    std::string addModel(const std::string& name, const TriMesh& mesh, const Json& metadata) override {
        return host().addModel(name, mesh, metadata);
    }
    void logError(const std::string& message) override { host().log(LogLevel::Error, message); }
    void logWarning(const std::string& message) override { host().log(LogLevel::Warning, message); }

    Logic logic_;  // last: its destructor cancels and joins its worker before the host goes
};

}  // namespace planner::sdk

#pragma once
// Writing a module in C++: derive from planner::sdk::Module and name it once with
// PLANNER_MODULE(...). The macro writes the C entry point; exceptions never cross the ABI.
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/abi/module_abi.h"
#include "planner/export.h"
#include "planner/json.h"
#include "planner/sdk/host.h"

namespace planner::sdk {

// Thrown by a command for a failure the user should read ("the volume must be positive").
class CommandError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class PLANNER_API Module {
public:
    explicit Module(Host host) : host_(std::move(host)) {}
    virtual ~Module();
    Module(const Module&) = delete;
    Module& operator=(const Module&) = delete;

    // main thread. A JSON array of {name, description, args?}.
    virtual Json commands() const = 0;
    // main thread. Throws CommandError (or any std::exception) for a failure.
    virtual Json call(const std::string& method, const Json& args) = 0;

    // any thread: queue `task` for the main thread (run by on_main_thread, in order).
    void runOnMainThread(std::function<void()> task);
    // main thread: run what was queued. Called by the entry glue.
    void drainMainThreadTasks();
    // any thread: a line in the host's log (the entry glue's error boundary writes details there).
    void logToHost(LogLevel level, const std::string& message) const { host_.log(level, message); }

protected:
    const Host& host() const { return host_; }

private:
    Host host_;
    std::mutex tasksMutex_;
    std::vector<std::function<void()>> tasks_;
};

// The C glue, shared by every module (lives in the common library).
namespace glue {
PLANNER_API void replyJson(void* replyCtx, PlannerReplyFn reply, bool ok, const Json& value);
PLANNER_API void callModule(Module* module, const char* method, const char* argsJson, void* replyCtx, PlannerReplyFn reply);
PLANNER_API void listCommands(const Module* module, void* replyCtx, PlannerReplyFn reply);
PLANNER_API void onMainThread(Module* module);
PLANNER_API void logCreateFailure(const PlannerHostV1* host, const char* moduleId, const char* what);
}  // namespace glue

template <class ModuleClass>
struct EntryGlue {
    static void* create(const PlannerHostV1* host) {
        // Any minor of our major: what a newer minor adds is asked for by interface id.
        if (host == nullptr || PLANNER_MODULE_ABI_MAJOR_OF(host->abi_version) != PLANNER_MODULE_ABI_MAJOR) return nullptr;
        try {
            return static_cast<Module*>(new ModuleClass(Host(host)));
        } catch (const std::exception& e) {
            glue::logCreateFailure(host, ModuleClass::kId, e.what());
        } catch (...) {
            glue::logCreateFailure(host, ModuleClass::kId, "unknown exception");
        }
        return nullptr;
    }
    static void destroy(void* instance) { delete static_cast<Module*>(instance); }
    static void list(void* instance, void* replyCtx, PlannerReplyFn reply) {
        glue::listCommands(static_cast<Module*>(instance), replyCtx, reply);
    }
    static void call(void* instance, const char* method, const char* args, void* replyCtx, PlannerReplyFn reply) {
        glue::callModule(static_cast<Module*>(instance), method, args, replyCtx, reply);
    }
    static void onMain(void* instance) { glue::onMainThread(static_cast<Module*>(instance)); }
    static const void* getInterface(void* /*instance*/, const char* id) {
        static const PlannerCommandsV1 commands{&list, &call};
        static const PlannerMainThreadV1 mainThread{&onMain};
        const std::string wanted = id ? id : "";
        if (wanted == PLANNER_IFACE_COMMANDS_V1) return &commands;
        if (wanted == PLANNER_IFACE_MAIN_THREAD_V1) return &mainThread;
        return nullptr;
    }
};

}  // namespace planner::sdk

// ModuleClass must have `static constexpr const char* kId` and a constructor taking Host.
#define PLANNER_MODULE(ModuleClass, NAME, VERSION, DESCRIPTION, PANEL_DIR)                          \
    extern "C" __attribute__((visibility("default"))) const PlannerModuleEntry* planner_module_entry(void) { \
        using Glue = ::planner::sdk::EntryGlue<ModuleClass>;                                        \
        static const PlannerModuleEntry entry{PLANNER_MODULE_ABI_VERSION, ModuleClass::kId, NAME,    \
                                              VERSION, DESCRIPTION, &Glue::create, &Glue::destroy,   \
                                              &Glue::getInterface, PANEL_DIR};                       \
        return &entry;                                                                               \
    }

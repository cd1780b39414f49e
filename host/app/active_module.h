#pragma once
// Which module the window (or the panel server) drives now, and every module it could drive.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "planner/host/event_loop.h"
#include "planner/host/model_store.h"
#include "planner/host/module_mailbox.h"
#include "planner/host/module_instance.h"
#include "planner/host/module_library.h"

namespace planner::app {

// One library found in the module search path: usable (ok) or refused with a message.
struct ModuleChoice {
    std::string path;
    bool ok = false;
    std::string message;
    host::ModuleDescriptor descriptor;
};

// The folder of the running executable (modules are searched beside it).
std::string executableDir();
// host::discoverModules(moduleSearchPath(exeDir)): probed out of process (verdicts cached),
// a module id provided twice refused the second time.
std::vector<ModuleChoice> discoverModules(const std::string& exeDir);

class ActiveModule {
public:
    using EventListener = host::ModuleInstance::EventListener;

    ActiveModule(host::ModelStore& store, host::MainThreadQueue& mainThread);
    ~ActiveModule();
    ActiveModule(const ActiveModule&) = delete;
    ActiveModule& operator=(const ActiveModule&) = delete;

    // main thread. Replaces the active module; throws std::runtime_error with the reason.
    void activate(const std::string& libraryPath);
    void deactivate();

    host::ModuleInstance* instance() { return instance_.get(); }
    std::string id() const;
    std::string panelDir() const;  // absolute, or empty
    bool hasCommand(const std::string& name);
    // main thread. {"ok":true,"result":...} or {"ok":false,"error":"..."}; never throws.
    Json call(const std::string& method, const Json& args);

    // What modules addressed to each other, kept across activations (a session saves it).
    host::ModuleMailbox& mailbox() { return mailbox_; }

    // main thread. Every event of whichever module is active; survives module changes.
    int subscribe(EventListener listener);
    void unsubscribe(int token);

private:
    host::ModelStore& store_;
    host::MainThreadQueue& mainThread_;
    // What one module addresses to another (compare's suggested volume for fat grafting): kept
    // across activations, handed to the addressee when it is active.
    host::ModuleMailbox mailbox_;
    std::unique_ptr<host::ModuleInstance> instance_;
    int instanceToken_ = 0;
    std::map<int, EventListener> listeners_;
    int nextToken_ = 1;
};

}  // namespace planner::app

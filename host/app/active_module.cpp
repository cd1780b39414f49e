#include "active_module.h"

#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace planner::app {

std::string executableDir() {
    std::error_code ec;
    const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::string(".") : self.parent_path().string();
}

std::vector<ModuleChoice> discoverModules(const std::string& exeDir) {
    // The CLI's discovery: the same probe cache, the same refusal of a duplicate module id.
    std::vector<ModuleChoice> choices;
    for (const host::ProbeResult& probe : host::discoverModules(host::moduleSearchPath(exeDir)))
        choices.push_back(ModuleChoice{probe.descriptor.path, probe.ok, probe.message, probe.descriptor});
    return choices;
}

ActiveModule::ActiveModule(host::ModelStore& store, host::MainThreadQueue& mainThread)
    : store_(store), mainThread_(mainThread) {}

ActiveModule::~ActiveModule() { deactivate(); }

void ActiveModule::activate(const std::string& libraryPath) {
    std::string error;
    auto library = host::ModuleLibrary::open(libraryPath, error);
    if (!library) throw std::runtime_error(error.empty() ? "cannot open " + libraryPath : error);
    auto log = [](int level, const std::string& message) {
        static const char* names[] = {"debug", "info", "warning", "error"};
        std::cerr << "[module " << names[level < 0 || level > 3 ? 1 : level] << "] " << message << "\n";
    };
    auto next = std::make_unique<host::ModuleInstance>(library, store_, mainThread_, log);
    deactivate();
    instance_ = std::move(next);
    instanceToken_ = instance_->subscribe([this](const Json& event) {
        const auto copy = listeners_;  // a listener may unsubscribe while we iterate
        for (const auto& [token, listener] : copy) listener(event);
    });
    mailbox_.attach(*instance_);
}

void ActiveModule::deactivate() {
    if (!instance_) return;
    mailbox_.detach(*instance_);
    instance_->unsubscribe(instanceToken_);
    instance_.reset();
}

std::string ActiveModule::id() const { return instance_ ? instance_->descriptor().id : std::string(); }
std::string ActiveModule::panelDir() const { return instance_ ? instance_->descriptor().panelDir : std::string(); }

bool ActiveModule::hasCommand(const std::string& name) {
    if (!instance_) return false;
    const Json commands = instance_->commands();
    if (!commands.is_array()) return false;
    for (const Json& c : commands)
        if (c.is_object() && c.value("name", "") == name) return true;
    return false;
}

Json ActiveModule::call(const std::string& method, const Json& args) {
    if (!instance_) return Json{{"ok", false}, {"error", "no module is active (choose one in the Modules menu)"}};
    try {
        const host::CallResult result = instance_->call(method, args);
        if (result.ok) return Json{{"ok", true}, {"result", result.value}};
        std::string message = method + " failed";
        if (result.value.is_object() && result.value.contains("error") && result.value["error"].is_string())
            message = result.value["error"].get<std::string>();
        return Json{{"ok", false}, {"error", message}};
    } catch (const std::exception& e) {
        return Json{{"ok", false}, {"error", std::string(method) + ": " + e.what()}};
    }
}

int ActiveModule::subscribe(EventListener listener) {
    const int token = nextToken_++;
    listeners_[token] = std::move(listener);
    return token;
}

void ActiveModule::unsubscribe(int token) { listeners_.erase(token); }

}  // namespace planner::app

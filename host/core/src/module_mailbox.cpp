#include "planner/host/module_mailbox.h"

#include <algorithm>

namespace planner::host {
namespace {

bool listsCommand(ModuleInstance& instance, const std::string& name) {
    const Json commands = instance.commands();
    if (!commands.is_array()) return false;
    return std::any_of(commands.begin(), commands.end(),
                       [&](const Json& c) { return c.is_object() && c.value("name", "") == name; });
}

}  // namespace

ModuleMailbox::~ModuleMailbox() {
    while (!attached_.empty()) detach(*attached_.back().instance);
}

void ModuleMailbox::attach(ModuleInstance& instance) {
    const std::string id = instance.descriptor().id;
    const int token = instance.subscribe([this, id](const Json& event) { post(event, id); });
    attached_.push_back({&instance, token, listsCommand(instance, "host.event")});
    for (const Json& event : kept(id)) deliver(instance, event);
}

void ModuleMailbox::detach(ModuleInstance& instance) {
    for (auto it = attached_.begin(); it != attached_.end(); ++it)
        if (it->instance == &instance) {
            instance.unsubscribe(it->token);
            attached_.erase(it);
            return;
        }
}

void ModuleMailbox::post(const Json& event, const std::string& fromModule) {
    if (!event.is_object() || !event.contains("for_module") || !event["for_module"].is_string()) return;
    if (!event.contains("type") || !event["type"].is_string()) return;
    const std::string to = event["for_module"].get<std::string>();
    if (to == fromModule) return;
    Json stamped = event;
    stamped["from_module"] = fromModule;  // said by the host, not by the sender
    kept_[to][event["type"].get<std::string>()] = stamped;
    const auto live = attached_;  // a delivery may attach or detach
    for (const Attached& a : live)
        if (a.instance->descriptor().id == to) deliver(*a.instance, stamped);
}

std::vector<Json> ModuleMailbox::kept(const std::string& moduleId) const {
    std::vector<Json> out;
    const auto it = kept_.find(moduleId);
    if (it == kept_.end()) return out;
    for (const auto& [type, event] : it->second) out.push_back(event);
    return out;
}

Json ModuleMailbox::keptAll() const {
    Json out = Json::object();
    for (const auto& [to, byType] : kept_)
        for (const auto& [type, event] : byType) out[to][type] = event;
    return out;
}

void ModuleMailbox::restore(const Json& saved) {
    kept_.clear();
    if (!saved.is_object()) return;
    for (const auto& [to, byType] : saved.items()) {
        if (!byType.is_object()) continue;
        for (const auto& [type, event] : byType.items())
            if (event.is_object() && event.value("type", "") == type && event.value("for_module", "") == to) kept_[to][type] = event;
    }
}

void ModuleMailbox::deliver(ModuleInstance& to, const Json& event) {
    for (const Attached& a : attached_)
        if (a.instance == &to && !a.listens) return;
    // The addressee's refusal (a malformed suggestion) is its own to log; the sender goes on.
    (void)to.call("host.event", Json{{"event", event}});
}

}  // namespace planner::host

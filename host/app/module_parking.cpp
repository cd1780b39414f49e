#include "module_parking.h"

#include "active_module.h"

namespace planner::app {

void ModuleParking::park(ActiveModule& module) {
    if (!module.instance() || !module.hasCommand("session.save")) return;
    const Json reply = module.call("session.save", Json::object());
    if (reply.value("ok", false) && !reply["result"].is_null()) parked_[module.id()] = reply["result"];
}

std::string ModuleParking::bringBack(ActiveModule& module) {
    const auto it = parked_.find(module.id());
    if (it == parked_.end() || !module.hasCommand("session.load")) return {};
    const Json state = std::move(it->second);
    parked_.erase(it);
    const Json args = state.is_object() ? state : Json{{"state", state}};
    const Json reply = module.call("session.load", args);
    return reply.value("ok", false) ? std::string() : reply.value("error", std::string("it refused its state"));
}

}  // namespace planner::app

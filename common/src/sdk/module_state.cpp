#include "planner/sdk/module_state.h"

namespace planner::sdk {

Json toJson(const ModuleState& state) {
    Json out = state.fields.is_object() ? state.fields : Json::object();
    out.erase("type");
    out["state"] = state.state;
    return out;
}

Json stateEvent(const ModuleState& state) {
    Json out = toJson(state);
    out["type"] = "state";
    return out;
}

bool isModuleStateName(const std::string& name) {
    for (const char* known : {"NULL", "READY", "PROCESS", "COMPLETE", "RESET", "DELETE"})
        if (name == known) return true;
    return false;
}

}  // namespace planner::sdk

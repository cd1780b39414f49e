#pragma once
// The module's state, as its panel reads it: the `state` command's answer, and the `state` event
// a module posts when it changed. One shape for both (docs/WRITING_A_MODULE.md, "The state"):
//
//   {"state": "READY", <the module's own fields: step, markers, ...>}           (the command)
//   {"type": "state", "state": "READY", <the same fields>}                     (the event)
//
// `state` is the module's lifecycle, one of NULL (nothing chosen), READY (idle, can run),
// PROCESS (a job runs), COMPLETE, RESET, DELETE (a job ended; a module may pass through these on
// its way back to READY). The event always carries the whole state, never a part: a panel can
// draw it as it comes. A module posts it from the thread that owns the fields it reads.
#include <string>

#include "planner/export.h"
#include "planner/json.h"

namespace planner::sdk {

struct ModuleState {
    std::string state;              // "state": NULL, READY, PROCESS, COMPLETE, RESET or DELETE
    Json fields = Json::object();   // the module's own fields, documented in its `state` command
};

// {"state", ...fields}: the `state` command's answer. A field named "state" or "type" in
// fields is overwritten (they are the protocol's).
PLANNER_API Json toJson(const ModuleState& state);
// {"type": "state", "state", ...fields}: the event.
PLANNER_API Json stateEvent(const ModuleState& state);

// True for the six names above.
PLANNER_API bool isModuleStateName(const std::string& name);

}  // namespace planner::sdk

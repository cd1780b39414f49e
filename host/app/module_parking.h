#pragma once
// Switching modules keeps each module's work: the module left is asked its "session.save"
// state, and handed it back through "session.load" when the surgeon comes back to it.
#include <map>
#include <string>

#include "planner/json.h"

namespace planner::app {

class ActiveModule;

class ModuleParking {
public:
    // Before the active module is replaced: keep its state (if it can save one).
    void park(ActiveModule& module);
    // After `module` became active: its parked state back (and forgotten). Empty, or why it
    // could not be restored (a model it worked on was deleted meanwhile).
    std::string bringBack(ActiveModule& module);
    void clear() { parked_.clear(); }

private:
    std::map<std::string, Json> parked_;  // module id -> its session.save reply
};

}  // namespace planner::app

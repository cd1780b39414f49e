#pragma once
// Events one module addresses to another: an event with "for_module": "fat-grafting" (compare's
// volume.suggested) is kept by the host and handed to that module through its "host.event"
// command ({"event": {..., "from_module": "compare"}}), at once when the addressee is live,
// else when it is next attached (the desktop runs one module at a time). The latest event of
// each type per addressee is kept and handed to every new instance: a suggestion holds until
// the next one replaces it. Modules never link each other; a module without a "host.event"
// command simply receives nothing.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "planner/host/module_instance.h"
#include "planner/json.h"

namespace planner::host {

class ModuleMailbox {
public:
    ModuleMailbox() = default;
    ~ModuleMailbox();  // detaches what is still attached
    ModuleMailbox(const ModuleMailbox&) = delete;
    ModuleMailbox& operator=(const ModuleMailbox&) = delete;

    // main thread. `instance` sends its addressed events through the mailbox and receives what
    // is kept for its id, now and later, until detach (before it is destroyed).
    void attach(ModuleInstance& instance);
    void detach(ModuleInstance& instance);

    // main thread. What `fromModule` posted: kept and delivered if it names a module.
    void post(const Json& event, const std::string& fromModule);
    // The events kept for `moduleId`, oldest type first.
    std::vector<Json> kept(const std::string& moduleId) const;
    // Everything kept, {addressee: {type: event}} (a saved session's "mailbox"), and back: what
    // `saved` holds replaces what is kept (entries that are not events addressed there are left
    // out); delivered to the addressees attached later.
    Json keptAll() const;
    void restore(const Json& saved);

private:
    void deliver(ModuleInstance& to, const Json& event);

    struct Attached {
        ModuleInstance* instance;
        int token;
        bool listens;  // lists a "host.event" command
    };
    std::vector<Attached> attached_;
    std::map<std::string, std::map<std::string, Json>> kept_;  // addressee -> type -> event
};

}  // namespace planner::host

#pragma once
// The one reader of a module's view.* and state events (their typed forms and wire formats:
// planner/sdk/view_events.h, planner/sdk/module_state.h). Every host consumer reads them here:
// the desktop's view and window, the tests' fixture checks. A module is untrusted: an event with
// a missing field, a wrong type, a non-finite coordinate or a triangle index out of its mesh is
// refused whole, with a message that names the field, never half applied.
#include <string>
#include <variant>

#include "planner/json.h"
#include "planner/sdk/module_state.h"
#include "planner/sdk/view_events.h"

namespace planner::host {

using ViewEvent = std::variant<sdk::ViewPick, sdk::ViewOverlay, sdk::ViewShow, sdk::ViewPreview>;

// An object whose "type" is a string starting with "view.".
bool isViewEvent(const Json& event);

// event -> out. False, out untouched, and error set (e.g. "view.overlay: points[2] must be
// [x, y, z], three finite numbers") when the event is malformed or of an unknown view.* type.
bool parseViewEvent(const Json& event, ViewEvent& out, std::string& error);

// The `state` command's answer or a `state` event -> out (fields: all but "type" and "state").
// False with error when it is not an object or its "state" is not one of the six names.
bool parseModuleState(const Json& stateOrEvent, sdk::ModuleState& out, std::string& error);

}  // namespace planner::host

#pragma once
// A command of a module's logic, its refusal turned into InputError with the logic's message
// (what planner-cli prints after "planner-cli: COMMAND: ").
#include <stdexcept>
#include <string>

#include "embedded_host.h"
#include "errors.h"
#include "planner/json.h"

namespace planner::python {

template <class Logic>
Json callModule(Logic& logic, EmbeddedHost& host, const std::string& method, const Json& args = Json::object()) {
    host.skipEvents();
    try {
        return logic.call(method, args);
    } catch (const std::exception& e) {
        throw InputError(e.what());
    }
}

inline Json positionJson(const Vec3& p) { return Json::array({p.x(), p.y(), p.z()}); }

}  // namespace planner::python

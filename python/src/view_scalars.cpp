#include "view_scalars.h"

#include "planner/host/view_event_parse.h"

namespace planner::python {

std::vector<double> shownScalars(const std::vector<Json>& events, const std::string& modelId) {
    std::vector<double> out;
    for (const Json& e : events) {
        if (!host::isViewEvent(e) || e["type"] != "view.show") continue;
        host::ViewEvent parsed;
        std::string error;
        if (!host::parseViewEvent(e, parsed, error)) continue;  // the module's own tests refuse it (host_core_tests)
        const auto& show = std::get<sdk::ViewShow>(parsed);
        for (const sdk::VertexScalars& s : show.scalars)
            if (s.modelId == modelId) out = s.values;
    }
    return out;
}

}  // namespace planner::python

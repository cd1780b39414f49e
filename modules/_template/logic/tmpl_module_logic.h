#pragma once
// The tmpl-module module's commands, without Qt or the ABI: the host's services come through
// sdk::LogicHost, so a test drives this class with a fake host.
#include <string>

#include "planner/json.h"
#include "planner/sdk/logic_host.h"
#include "planner/sdk/module_state.h"
#include "tmpl_module_parameters.h"

namespace planner::tmpl_module {

// y = scale * x: the place for the module's science (replace compute() and Parameters).
double compute(const Parameters& p, double x);

class TmplModuleLogic {
public:
    static constexpr const char* kModuleId = "tmpl-module";
    explicit TmplModuleLogic(sdk::LogicHost& host) : host_(host) {}

    // state, params.table, params.set, compute, cli.flags, cli.plan.
    Json commands() const;
    // Throws sdk::CommandError with a sentence for the user.
    Json call(const std::string& method, const Json& args);

private:
    Json dispatch(const std::string& method, const Json& args);
    sdk::ModuleState state() const;

    sdk::LogicHost& host_;
    Parameters params_{};
    Json last_ = nullptr;  // the last compute's answer
};

}  // namespace planner::tmpl_module

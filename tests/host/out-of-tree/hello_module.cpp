#include "planner/sdk/module.h"

namespace {

class HelloModule final : public planner::sdk::Module {
public:
    static constexpr const char* kId = "hello";
    explicit HelloModule(planner::sdk::Host host) : Module(std::move(host)) {}
    planner::Json commands() const override { return planner::Json::array({{{"name", "hello"}, {"description", "greets"}}}); }
    planner::Json call(const std::string& method, const planner::Json& args) override {
        if (method != "hello") throw planner::sdk::CommandError("unknown command '" + method + "'");
        return planner::Json{{"greeting", "hello " + args.value("name", std::string("world"))}};
    }
};

}  // namespace

PLANNER_MODULE(HelloModule, "Hello", "0.1.0", "Built outside the tree", nullptr)

#include "planner/host/script_runner.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <regex>

#include "planner/io/mesh_io.h"
#include "planner/units.h"

namespace planner::host {

std::string loadModelFile(ModelStore& store, const std::string& path, const std::string& unit, double scale) {
    const auto parsedUnit = parseLengthUnit(unit.empty() ? "dm" : unit);
    if (!parsedUnit) throw std::invalid_argument("unknown unit '" + unit + "' (use mm, cm, dm or m)");
    if (!(scale > 0.0) || !std::isfinite(scale)) throw std::invalid_argument("the scale must be a positive number");
    io::ImportedMesh imported = io::readMesh(path, io::ImportOptions{*parsedUnit, scale});
    Json metadata{{"source", {{"path", path}, {"format", imported.format}, {"unit", unitName(*parsedUnit)},
                              {"scale", scale}, {"to_dm", imported.toDecimetres}}}};
    return store.add(std::filesystem::path(path).stem().string(), std::move(imported.mesh), std::move(metadata));
}

ScriptRunner::ScriptRunner(ModuleInstance& module, ModelStore& store, std::function<void(double)> pump)
    : module_(module), store_(store), pump_(std::move(pump)) {
    token_ = module_.subscribe([this](const Json& event) { events_.push_back(event); });
}

ScriptRunner::~ScriptRunner() { module_.unsubscribe(token_); }

Json ScriptRunner::substitute(const Json& value) const {
    if (value.is_object()) {
        Json out = Json::object();
        for (auto it = value.begin(); it != value.end(); ++it) out[it.key()] = substitute(it.value());
        return out;
    }
    if (value.is_array()) {
        Json out = Json::array();
        for (const auto& item : value) out.push_back(substitute(item));
        return out;
    }
    if (!value.is_string()) return value;
    static const std::regex ref(R"(\$\{([A-Za-z0-9_]+)(?:\.([A-Za-z0-9_]+))?\})");
    const std::string text = value.get<std::string>();
    std::smatch whole;
    // A string that is exactly one reference takes the referenced value with its JSON type.
    if (std::regex_match(text, whole, ref)) {
        const auto it = vars_.find(whole[1]);
        if (it == vars_.end()) return value;
        if (whole[2].matched) return it->second.is_object() ? it->second.value(whole[2].str(), Json()) : Json();
        return it->second;
    }
    return value;
}

bool ScriptRunner::waitFor(const Json& s, ScriptOutcome& outcome) {
    const std::string type = s.value("wait_for", "");
    const Json where = s.value("where", Json::object());
    const Json failOn = s.value("fail_on", Json::array({"error"}));
    const double timeout = s.value("timeout_s", 300.0);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
    auto matches = [&](const Json& e) {
        if (e.value("type", "") != type) return false;
        for (auto it = where.begin(); it != where.end(); ++it)
            if (!e.contains(it.key()) || e[it.key()] != it.value()) return false;
        return true;
    };
    for (;;) {
        while (!events_.empty()) {
            const Json event = events_.front();
            events_.erase(events_.begin());
            if (matches(event)) {
                if (s.contains("as")) vars_[s["as"].get<std::string>()] = event;
                return true;
            }
            for (const auto& bad : failOn) {
                if (bad.is_string() && event.value("type", "") == bad.get<std::string>()) {
                    outcome.message = event.value("message", "the module reported " + bad.get<std::string>());
                    return false;
                }
            }
        }
        const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
        if (left <= 0) {
            outcome.message = "no '" + type + "' event within " + std::to_string(static_cast<int>(timeout)) + " s";
            return false;
        }
        pump_(std::min(left, 0.1));
    }
}

bool ScriptRunner::step(const Json& s, ScriptOutcome& outcome, const std::function<void(const Json&)>& print) {
    if (!s.is_object()) {
        outcome.message = "a script step must be a JSON object";
        return false;
    }
    if (s.contains("load_model")) {
        try {
            const Json resolved = substitute(s);
            const std::string id = loadModelFile(store_, resolved["load_model"].get<std::string>(), resolved.value("units", "dm"),
                                                 resolved.value("scale", 1.0));
            vars_[s.value("as", "model")] = id;
            return true;
        } catch (const std::exception& e) {
            outcome.message = e.what();
            return false;
        }
    }
    if (s.contains("call")) {
        events_.clear();
        const std::string method = s["call"].get<std::string>();
        const CallResult result = module_.call(method, substitute(s.value("args", Json::object())));
        const bool expectError = s.value("expect_error", false);
        if (result.ok == expectError) {
            outcome.message = result.ok ? method + " succeeded but the script expected an error"
                                        : method + ": " + result.value.value("error", "failed");
            return false;
        }
        if (s.contains("as")) vars_[s["as"].get<std::string>()] = result.value;
        if (s.value("print", false)) {
            outcome.printed.push_back(result.value);
            if (print) print(result.value);
        }
        return true;
    }
    if (s.contains("wait_for")) return waitFor(s, outcome);
    outcome.message = "a script step needs load_model, call or wait_for: " + s.dump();
    return false;
}

ScriptOutcome ScriptRunner::run(const Json& steps, const std::function<void(const Json&)>& print) {
    ScriptOutcome outcome;
    if (!steps.is_array()) {
        outcome.message = "the script's steps must be a JSON array";
        return outcome;
    }
    for (const auto& s : steps)
        if (!step(s, outcome, print)) return outcome;
    outcome.ok = true;
    return outcome;
}

}  // namespace planner::host

#include "planner/host/script_runner.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <regex>

#include "planner/io/mesh_io.h"
#include "planner/units.h"

namespace planner::host {
namespace {

// A module's "exit_code"/"exit_reason" in `value`, kept when it is the highest so far.
void takeExitCode(const Json& value, ScriptOutcome& outcome) {
    if (!value.is_object() || !value.contains("exit_code") || !value["exit_code"].is_number_integer()) return;
    const long long code = value["exit_code"].get<long long>();
    if (code < 1 || code > 125 || code <= outcome.exitCode) return;
    outcome.exitCode = static_cast<int>(code);
    const Json reason = value.value("exit_reason", Json());
    outcome.exitReason = reason.is_string() ? reason.get<std::string>() : std::string();
}

// Library exceptions (JSON type errors, bad_alloc, ...) are not a message for a person.
std::string messageOf(const std::exception& e, const std::string& where) {
    if (dynamic_cast<const std::runtime_error*>(&e) || dynamic_cast<const std::invalid_argument*>(&e)) return e.what();
    std::cerr << "[error] script runner: internal error in " << where << ": " << e.what() << "\n";  // the detail: the log
    return "internal error in " + where + " (the details are in the log)";
}

}  // namespace

std::string loadModelFile(ModelStore& store, const std::string& path, const std::string& unit, double scale) {
    const auto parsedUnit = parseLengthUnit(unit.empty() ? "dm" : unit);
    if (!parsedUnit) throw std::invalid_argument("unknown unit '" + unit + "' (use mm, cm, dm or m)");
    if (!(scale > 0.0) || !std::isfinite(scale)) throw std::invalid_argument("the scale must be a positive number");
    io::ImportedMesh imported = io::readMesh(path, io::ImportOptions{*parsedUnit, scale});
    Json metadata{{"source", {{"path", path}, {"format", imported.format}, {"unit", unitName(*parsedUnit)},
                              {"scale", scale}, {"to_dm", imported.toDecimetres}, {"sha256", imported.sha256}}}};
    for (const auto& w : imported.warnings) std::cerr << "[warning] " << w << "\n";
    if (!imported.warnings.empty()) metadata["source"]["warnings"] = imported.warnings;
    if (!imported.frame.empty()) metadata["source"]["frame"] = imported.frame;  // the file's SPACE= (RAS was turned into LPS)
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
                    takeExitCode(event, outcome);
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
    for (const char* key : {"load_model", "call", "wait_for", "as"})
        if (s.contains(key) && !s[key].is_string()) {
            outcome.message = std::string("a script step's \"") + key + "\" must be a string: " + s.dump();
            return false;
        }
    if (s.contains("load_model")) {
        try {
            const Json resolved = substitute(s);
            if (resolved.contains("units") && !resolved["units"].is_string())
                throw std::invalid_argument("a load_model step's \"units\" must be text (mm, cm, dm or m)");
            if (resolved.contains("scale") && !resolved["scale"].is_number())
                throw std::invalid_argument("a load_model step's \"scale\" must be a number");
            const std::string id = loadModelFile(store_, resolved["load_model"].get<std::string>(), resolved.value("units", "dm"),
                                                 resolved.value("scale", 1.0));
            vars_[s.value("as", "model")] = id;
            return true;
        } catch (const std::exception& e) {
            outcome.message = messageOf(e, "load_model");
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
        takeExitCode(result.value, outcome);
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
        if (!step(s, outcome, print)) {
            if (outcome.exitCode == 0) outcome.exitCode = 1;
            return outcome;
        }
    outcome.ok = true;
    return outcome;
}

}  // namespace planner::host

#include "planner/sdk/parameter_table.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "planner/parse_number.h"

namespace planner::sdk {
namespace {

// The shortest %g text that reads back as `x` ("0.05", "1e-08", "1e+09").
std::string shortestText(double x) {
    char text[40];
    for (int digits = 6; digits <= 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, x);
        if (std::strtod(text, nullptr) == x) break;
    }
    return text;
}

std::string withUnit(const std::string& unit) { return unit.empty() ? "" : " " + unit; }

std::string rangeMessage(const ParamSpec& s, const std::string& got) {
    char text[200];
    std::snprintf(text, sizeof text, " must be between %g and %g%s (got %s)", s.min, s.max, withUnit(s.unit).c_str(),
                  got.c_str());
    return s.key + text;
}

// "\"a\", \"b\" or \"c\""
std::string choiceList(const std::vector<std::string>& choices) {
    std::string list;
    for (std::size_t i = 0; i < choices.size(); ++i)
        list += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + ("\"" + choices[i] + "\"");
    return list;
}

double checkNumber(const ParamSpec& s, const Json& v) {
    if (v.is_string()) {  // the CLI passes every flag as a string: decimal, whole, finite
        try {
            return parseDecimal(v.get<std::string>(), s.key, s.min, s.max, s.unit);
        } catch (const NumberError& e) {
            throw ParameterError(e.what());
        }
    }
    if (!v.is_number()) throw ParameterError(s.key + " must be a number" + (s.unit.empty() ? "" : " (" + s.unit + ")"));
    const double x = v.get<double>();
    if (!std::isfinite(x)) throw ParameterError(s.key + " must be a finite number");
    if (x < s.min || x > s.max) throw ParameterError(rangeMessage(s, shortestText(x)));
    return x;
}

long long checkInteger(const ParamSpec& s, const Json& v) {
    const auto lo = static_cast<long long>(s.min), hi = static_cast<long long>(s.max);
    if (v.is_string()) {
        try {
            return parseInteger(v.get<std::string>(), s.key, lo, hi);
        } catch (const NumberError& e) {
            throw ParameterError(e.what());
        }
    }
    const std::string whole = s.key + " must be a whole number between " + std::to_string(lo) + " and " + std::to_string(hi);
    if (v.is_number_float()) {  // a panel's number: JavaScript has no integers
        const double x = v.get<double>();
        if (!std::isfinite(x) || std::floor(x) != x) throw ParameterError(whole);
        if (x < s.min || x > s.max) throw ParameterError(whole + " (got " + shortestText(x) + ")");
        return static_cast<long long>(x);
    }
    if (!v.is_number_integer()) throw ParameterError(whole);
    if (v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(hi))
        throw ParameterError(whole + " (got " + v.dump() + ")");
    const long long x = v.get<long long>();
    if (x < lo || x > hi) throw ParameterError(whole + " (got " + std::to_string(x) + ")");
    return x;
}

bool checkOnOff(const ParamSpec& s, const Json& v) {
    if (v.is_boolean()) return v.get<bool>();
    if (v.is_string()) {
        const std::string t = v.get<std::string>();
        if (t == "on" || t == "true" || t == "1" || t == "yes") return true;
        if (t == "off" || t == "false" || t == "0" || t == "no") return false;
    }
    throw ParameterError(s.key + " must be on or off");
}

Json checkVector3(const ParamSpec& s, const Json& v) {
    if (!v.is_array() || v.size() != 3) throw ParameterError(s.key + " must be [x, y, z]");
    Json out = Json::array();
    for (const auto& c : v) {
        if (!c.is_number() || !std::isfinite(c.get<double>())) throw ParameterError(s.key + " must be three numbers");
        out.push_back(c.get<double>());
    }
    return out;
}

std::string markdownCell(std::string text) {
    std::string out;
    for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
}

}  // namespace

const char* paramKindName(ParamKind kind) {
    switch (kind) {
    case ParamKind::Number: return "number";
    case ParamKind::Integer: return "integer";
    case ParamKind::Choice: return "choice";
    case ParamKind::OnOff: return "on-off";
    case ParamKind::Switch: return "switch";
    case ParamKind::Vector3: return "vector3";
    case ParamKind::Text: return "text";
    }
    return "text";
}

const char* paramGroupName(ParamGroup group) {
    switch (group) {
    case ParamGroup::Basic: return "basic";
    case ParamGroup::Advanced: return "advanced";
    case ParamGroup::Region: return "region";
    }
    return "basic";
}

Json checkParameterValue(const ParamSpec& s, const Json& v) {
    switch (s.kind) {
    case ParamKind::Number: return checkNumber(s, v);
    case ParamKind::Integer: return checkInteger(s, v);
    case ParamKind::Choice:
        if (v.is_string())
            for (const auto& c : s.choices)
                if (c == v.get<std::string>()) return c;
        throw ParameterError(s.key + " must be " + choiceList(s.choices));
    case ParamKind::OnOff:
    case ParamKind::Switch: return checkOnOff(s, v);
    case ParamKind::Vector3: return checkVector3(s, v);
    case ParamKind::Text:
        if (!v.is_string()) throw ParameterError(s.key + " must be text");
        return v;
    }
    throw ParameterError(s.key + ": unknown kind");
}

Json paramSpecJson(const ParamSpec& s, const Json& defaultValue) {
    Json j{{"key", s.key},     {"kind", paramKindName(s.kind)}, {"label", s.label}, {"help", s.help},
           {"group", paramGroupName(s.group)}, {"default", defaultValue}};
    if (!s.unit.empty()) j["unit"] = s.unit;
    if (s.kind == ParamKind::Number || s.kind == ParamKind::Integer) {
        j["min"] = s.min;
        j["max"] = s.max;
        if (s.step > 0) j["step"] = s.step;
    }
    if (!s.choices.empty()) j["choices"] = s.choices;
    if (!s.choiceLabels.empty()) j["choice_labels"] = s.choiceLabels;
    if (!s.flag.empty()) j["flag"] = s.flag;
    if (s.required) j["required"] = true;
    if (s.first) j["first"] = true;
    return j;
}

std::string asciiUnit(const std::string& unit) {
    std::string out;
    for (std::size_t i = 0; i < unit.size(); ++i) {
        if (unit.compare(i, 2, "³") == 0) out += '3', ++i;
        else if (unit.compare(i, 2, "²") == 0) out += '2', ++i;
        else out += unit[i];
    }
    return out;
}

CliFlag cliFlagFor(const ParamSpec& s, const Json& d) {
    CliFlag f;
    f.name = s.flag;
    f.param = s.key;
    f.unit = asciiUnit(s.unit);
    f.required = s.required;
    f.help = (s.group == ParamGroup::Advanced ? "advanced: " : "") + s.help;
    switch (s.kind) {
    case ParamKind::Number:
        f.kind = CliFlagKind::Number;
        f.defaultValue = shortestText(d.get<double>());
        break;
    case ParamKind::Integer:
        f.kind = CliFlagKind::Integer;
        f.defaultValue = std::to_string(d.get<long long>());
        break;
    case ParamKind::Choice:
        f.kind = CliFlagKind::Choice;
        f.defaultValue = d.get<std::string>();
        break;
    case ParamKind::OnOff:
        f.kind = CliFlagKind::Choice;
        f.choices = {"on", "off"};
        f.defaultValue = d.get<bool>() ? "on" : "off";
        break;
    case ParamKind::Switch: f.kind = CliFlagKind::Switch; break;  // off unless given
    case ParamKind::Vector3:
    case ParamKind::Text: f.kind = CliFlagKind::Text; break;
    }
    if (f.kind == CliFlagKind::Number || f.kind == CliFlagKind::Integer) f.min = s.min, f.max = s.max;
    if (s.kind == ParamKind::Choice) f.choices = s.choices;
    return f;
}

std::string parameterTableMarkdown(const Json& table) {
    std::ostringstream out;
    out << "## " << table.value("module", "") << "\n\n"
        << "| Key | CLI flag | Unit | Accepted | Default | Group | Label: meaning |\n"
        << "|---|---|---|---|---|---|---|\n";
    for (const auto& p : table.at("parameters")) {
        const std::string kind = p.value("kind", "");
        std::string accepted;
        if (kind == "number" || kind == "integer")
            accepted = (kind == "integer" ? "whole, " : "") + shortestText(p["min"].get<double>()) + " .. " +
                       shortestText(p["max"].get<double>());
        else if (kind == "choice")
            for (const auto& c : p["choices"]) accepted += (accepted.empty() ? "" : ", ") + c.get<std::string>();
        else if (kind == "on-off") accepted = "on, off";
        else if (kind == "switch") accepted = "on, off (CLI: the bare flag)";
        else if (kind == "vector3") accepted = "[x, y, z]";
        else accepted = "text";
        const Json& d = p["default"];
        std::string shown = d.is_string() ? d.get<std::string>()
                            : d.is_boolean() ? (d.get<bool>() ? "on" : "off")
                            : d.is_number_float() ? shortestText(d.get<double>())
                                                  : d.dump();
        if (d.is_array()) {
            shown = "[";
            for (std::size_t i = 0; i < d.size(); ++i) shown += (i ? ", " : "") + shortestText(d[i].get<double>());
            shown += "]";
        }
        const std::string flag = p.contains("flag") ? "`--" + p["flag"].get<std::string>() + "`" : "–";
        out << "| `" << p["key"].get<std::string>() << "` | " << flag << " | " << p.value("unit", "") << " | "
            << markdownCell(accepted) << " | " << markdownCell(shown) << (p.value("required", false) ? " (CLI: required)" : "")
            << " | " << p.value("group", "") << " | " << markdownCell(p.value("label", "") + ": " + p.value("help", ""))
            << " |\n";
    }
    return out.str();
}

}  // namespace planner::sdk

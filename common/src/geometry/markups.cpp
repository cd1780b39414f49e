#include "planner/geometry/markups.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "planner/files/write_file_atomically.h"
#include "planner/json.h"
#include "planner/json_overflow.h"
#include "planner/read_file.h"
#include "planner/units.h"

namespace planner::geometry {

namespace {
[[noreturn]] void fail(const std::string& name, const std::string& what) { throw MarkupsError(name + ": " + what); }

// A coordinateUnits value: UCUM text, or a coded entry [code, scheme, meaning] whose code is it.
double millimetresPerUnit(const std::string& name, const Json& units) {
    std::string code;
    if (units.is_string()) code = units.get<std::string>();
    else if (units.is_array() && units.size() == 3 && units[0].is_string()) code = units[0].get<std::string>();
    else fail(name, "coordinateUnits is neither a unit nor a coded entry [code, scheme, meaning]");
    if (code == "um") return 1e-3;
    const auto unit = parseLengthUnit(code);
    if (!unit) fail(name, "unknown coordinateUnits \"" + code + "\" (expected mm, um, cm, dm or m)");
    return lengthFactor(*unit, LengthUnit::Millimetre);
}

std::string textOr(const Json& object, const char* key, const std::string& otherwise) {
    return object.is_object() && object.contains(key) && object[key].is_string() ? object[key].get<std::string>() : otherwise;
}

size_t countPoints(const Json& markup) {
    return markup.is_object() && markup.contains("controlPoints") && markup["controlPoints"].is_array()
               ? markup["controlPoints"].size()
               : 0;
}

std::string describeMarkups(const Json& list) {
    std::string text;
    for (size_t i = 0; i < list.size(); ++i) {
        const Json& m = list[i];
        text += (i ? ", " : "") + std::to_string(i + 1) + " \"" + textOr(m, "name", "") + "\" (" +
                textOr(m, "type", "?") + ", " + std::to_string(countPoints(m)) + " points)";
    }
    return text;
}

// The markup `choice` names, or the only one, or the only closed curve.
const Json& chooseMarkup(const std::string& name, const Json& list, const MarkupsChoice& choice) {
    if (choice.number != 0 && !choice.name.empty())
        for (const Json& m : list)
            if (textOr(m, "name", "") == choice.name) return chooseMarkup(name, list, {choice.name, 0});
    if (choice.number != 0) {
        if (choice.number < 1 || static_cast<size_t>(choice.number) > list.size())
            fail(name, "there is no markup number " + std::to_string(choice.number) + " (the file holds " +
                           std::to_string(list.size()) + ": " + describeMarkups(list) + ")");
        return list[static_cast<size_t>(choice.number - 1)];
    }
    std::vector<size_t> found;
    if (!choice.name.empty()) {
        for (size_t i = 0; i < list.size(); ++i)
            if (textOr(list[i], "name", "") == choice.name) found.push_back(i);
        if (found.empty()) fail(name, "no markup is named \"" + choice.name + "\" (the file holds " + describeMarkups(list) + ")");
        if (found.size() > 1)
            fail(name, std::to_string(found.size()) + " markups are named \"" + choice.name + "\"; choose one by number (" +
                           describeMarkups(list) + ")");
        return list[found[0]];
    }
    if (list.size() == 1) return list[0];
    for (size_t i = 0; i < list.size(); ++i)
        if (textOr(list[i], "type", "") == "ClosedCurve") found.push_back(i);
    if (found.size() == 1) return list[found[0]];
    fail(name, "the file holds " + std::to_string(list.size()) + " markups (" + describeMarkups(list) +
                   "); choose one by name or number");
}

std::vector<MarkupMeasurement> readMeasurements(const Json& markup) {
    std::vector<MarkupMeasurement> out;
    if (!markup.contains("measurements") || !markup["measurements"].is_array()) return out;
    for (const Json& m : markup["measurements"]) {
        if (!m.is_object() || !m.contains("value") || !m["value"].is_number()) continue;
        MarkupMeasurement x;
        x.name = textOr(m, "name", "");
        x.value = m["value"].get<double>();
        if (m.contains("units") && m["units"].is_array() && !m["units"].empty() && m["units"][0].is_string())
            x.units = m["units"][0].get<std::string>();
        else
            x.units = textOr(m, "units", "");
        if (std::isfinite(x.value)) out.push_back(x);
    }
    return out;
}

// 1e400 and the like: which marker, which coordinate (the JSON library says "number overflow").
std::string overflowMessage(const std::string& jsonText) {
    const JsonOverflow o = findJsonOverflow(jsonText);
    const auto& p = o.path;
    if (o.found && p.size() == 6 && p[0] == "markups" && p[2] == "controlPoints" && p[4] == "position" && p[5].size() == 1 &&
        p[5][0] >= '0' && p[5][0] <= '2')
        return "control point " + std::to_string(std::stoll(p[3]) + 1) + " has its " + std::string(1, "xyz"[p[5][0] - '0']) +
               " coordinate " + o.token + " out of the range of numbers";
    std::string where;
    for (const auto& k : p) where += (where.empty() ? "" : ".") + k;
    return "a number out of range" + (o.found ? " (" + o.token + (where.empty() ? "" : " at " + where) + ")" : std::string());
}

}  // namespace

MarkupsChoice markupsChoiceFrom(const std::string& text) {
    MarkupsChoice choice;
    choice.name = text;
    const bool digits = !text.empty() && text.size() <= 6 &&
                        std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (digits && std::stoi(text) >= 1) choice.number = std::stoi(text);
    return choice;
}

Markups parseMarkups(const std::string& jsonText, const std::string& nameForErrors, const MarkupsChoice& choice) {
    const std::string& name = nameForErrors;
    Json doc;
    try {
        doc = Json::parse(jsonText);
    } catch (const Json::parse_error& e) {
        fail(name, std::string("not valid JSON (") + e.what() + ")");
    } catch (const Json::out_of_range&) {
        fail(name, overflowMessage(jsonText));
    }
    if (!doc.is_object() || !doc.contains("markups") || !doc["markups"].is_array() || doc["markups"].empty())
        fail(name, "no markup in the file (expected a \"markups\" list as 3D Slicer writes it)");
    const Json& markup = chooseMarkup(name, doc["markups"], choice);
    if (!markup.is_object()) fail(name, "the markup is not an object");
    Markups out;
    out.name = textOr(markup, "name", "");
    if (markup.contains("type")) {
        if (!markup["type"].is_string()) fail(name, "the markup's type is not text");
        out.type = markup["type"].get<std::string>();
    }
    double toMm = 1.0;
    if (markup.contains("coordinateUnits")) toMm = millimetresPerUnit(name, markup["coordinateUnits"]);
    // Slicer's RAS differs from the file frame (LPS) by the sign of x and y.
    bool ras = false;
    if (markup.contains("coordinateSystem")) {
        const Json& system = markup["coordinateSystem"];
        const std::string s = system.is_string() ? system.get<std::string>() : std::string("?");
        if (s == "RAS") ras = true;
        else if (s != "LPS") fail(name, "unknown coordinateSystem \"" + s + "\" (expected LPS or RAS)");
    }
    if (!markup.contains("controlPoints") || !markup["controlPoints"].is_array() || markup["controlPoints"].empty())
        fail(name, "the markup has no control points");
    out.measurements = readMeasurements(markup);
    int index = 0;
    for (const Json& cp : markup["controlPoints"]) {
        ++index;
        MarkupPoint point;
        point.label = "point " + std::to_string(index);
        if (cp.is_object() && cp.contains("label") && cp["label"].is_string() && !cp["label"].get<std::string>().empty())
            point.label = cp["label"].get<std::string>();
        // A point Slicer has a slot for but no position (placement not finished, or unset).
        if (textOr(cp, "positionStatus", "defined") == "undefined") {
            out.notes.push_back("control point \"" + point.label + "\" is skipped: its position is undefined");
            continue;
        }
        if (!cp.is_object() || !cp.contains("position") || !cp["position"].is_array() || cp["position"].size() != 3)
            fail(name, "control point \"" + point.label + "\" has no position of three numbers");
        for (int k = 0; k < 3; ++k) {
            const Json& c = cp["position"][static_cast<size_t>(k)];
            if (!c.is_number()) fail(name, "control point \"" + point.label + "\" has a non-numeric coordinate");
            const double value = c.get<double>();
            if (!std::isfinite(value)) fail(name, "control point \"" + point.label + "\" has a non-finite coordinate");
            point.positionMm(k) = value * toMm;
        }
        if (ras) {
            point.positionMm(0) = -point.positionMm(0);
            point.positionMm(1) = -point.positionMm(1);
        }
        out.points.push_back(point);
    }
    if (out.points.empty()) fail(name, "the markup has no control point with a defined position");
    return out;
}

Markups readMarkups(const std::string& path, const MarkupsChoice& choice) {
    std::string text;
    try {
        text = readRegularFile(path, kMaxMarkupsFileBytes, "markups file");
    } catch (const FileReadError& e) {
        throw MarkupsError(e.what());
    }
    return parseMarkups(text, path, choice);
}

std::string markupsToJson(const Markups& markups) {
    Json points = Json::array();
    int index = 0;
    for (const auto& p : markups.points) {
        ++index;
        points.push_back({{"id", std::to_string(index)},
                          {"label", p.label},
                          {"position", {p.positionMm(0), p.positionMm(1), p.positionMm(2)}},
                          {"positionStatus", "defined"}});
    }
    Json measurements = Json::array();
    for (const auto& m : markups.measurements)
        measurements.push_back({{"name", m.name}, {"enabled", true}, {"value", m.value}, {"units", m.units},
                                {"printFormat", "%-#4.4g%s"}});
    Json markup = {{"type", markups.type},
                   {"coordinateSystem", "LPS"},
                   {"coordinateUnits", "mm"},
                   {"controlPoints", points},
                   {"measurements", measurements}};
    if (!markups.name.empty()) markup["name"] = markups.name;
    Json doc = {{"@schema",
                 "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/"
                 "markups-schema-v1.0.3.json#"},
                {"markups", Json::array({markup})}};
    return doc.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

void writeMarkups(const std::string& path, const Markups& markups) {
    try {
        files::writeFileAtomically(path, markupsToJson(markups));
    } catch (const files::FileWriteError& e) {
        throw MarkupsError(e.what());
    }
}

}  // namespace planner::geometry

#include "planner/geometry/markups.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "planner/json.h"
#include "planner/json_overflow.h"
#include "planner/read_file.h"
#include "planner/units.h"

namespace planner::geometry {

namespace {
[[noreturn]] void fail(const std::string& name, const std::string& what) { throw MarkupsError(name + ": " + what); }

double millimetresPerUnit(const std::string& name, const std::string& unitText) {
    const auto unit = parseLengthUnit(unitText);
    if (!unit) fail(name, "unknown coordinateUnits \"" + unitText + "\" (expected mm, cm, dm or m)");
    return lengthFactor(*unit, LengthUnit::Millimetre);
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

Markups parseMarkups(const std::string& jsonText, const std::string& nameForErrors) {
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
    const Json& markup = doc["markups"][0];
    if (!markup.is_object()) fail(name, "the first markup is not an object");
    Markups out;
    if (markup.contains("type")) {
        if (!markup["type"].is_string()) fail(name, "the markup's type is not text");
        out.type = markup["type"].get<std::string>();
    }
    double toMm = 1.0;
    if (markup.contains("coordinateUnits")) {
        const Json& units = markup["coordinateUnits"];
        if (!units.is_string()) fail(name, "coordinateUnits is not text");
        toMm = millimetresPerUnit(name, units.get<std::string>());
    }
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
    int index = 0;
    for (const Json& cp : markup["controlPoints"]) {
        ++index;
        MarkupPoint point;
        point.label = "point " + std::to_string(index);
        if (cp.is_object() && cp.contains("label") && cp["label"].is_string() && !cp["label"].get<std::string>().empty())
            point.label = cp["label"].get<std::string>();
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
    return out;
}

Markups readMarkups(const std::string& path) {
    std::string text;
    try {
        text = readRegularFile(path, kMaxMarkupsFileBytes, "markups file");
    } catch (const FileReadError& e) {
        throw MarkupsError(e.what());
    }
    return parseMarkups(text, path);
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
    Json doc = {{"@schema",
                 "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/"
                 "markups-schema-v1.0.3.json#"},
                {"markups",
                 {{{"type", markups.type},
                   {"coordinateSystem", "LPS"},
                   {"coordinateUnits", "mm"},
                   {"controlPoints", points}}}}};
    return doc.dump(2) + "\n";
}

void writeMarkups(const std::string& path, const Markups& markups) {
    const std::string temporary = path + ".tmp";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) throw MarkupsError(path + ": cannot write the file");
        out << markupsToJson(markups);
        out.flush();
        if (!out) {
            std::remove(temporary.c_str());
            throw MarkupsError(path + ": writing failed");
        }
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        std::remove(temporary.c_str());
        throw MarkupsError(path + ": cannot replace the file");
    }
}

}  // namespace planner::geometry

#include "module_sem.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace planner::cli {
namespace {

std::string escaped(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string number(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", x);
    return text;
}

// "volume-cm3" -> "volume_cm3": SEM names are identifiers.
std::string identifier(const std::string& flag) {
    std::string s = flag;
    for (char& c : s)
        if (c == '-' || c == '.') c = '_';
    return s;
}

// "volume-cm3" -> "Volume cm3"
std::string label(const Json& f) {
    std::string s = f["name"].get<std::string>();
    for (char& c : s)
        if (c == '-') c = ' ';
    if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
    const std::string unit = f.value("unit", "");
    return unit.empty() || s.find(unit) != std::string::npos ? s : s + " (" + unit + ")";
}

void common(std::ostringstream& out, const Json& f, const std::string& indent) {
    const std::string name = f["name"].get<std::string>();
    out << indent << "<name>" << identifier(name) << "</name>\n"
        << indent << "<longflag>" << name << "</longflag>\n"
        << indent << "<label>" << escaped(label(f)) << "</label>\n"
        << indent << "<description>" << escaped(f.value("help", "")) << (f.value("required", false) ? " (required)" : "")
        << "</description>\n";
}

void parameter(std::ostringstream& out, const Json& f) {
    const std::string kind = f.value("kind", "text");
    const std::string name = f["name"].get<std::string>();
    const std::string in = "      ";
    // Slicer's models are in mm: its runs say so, whatever the command line's default.
    std::string def = f.value("default", "");
    if (name == "units") def = "mm";
    if (kind == "input-file") {
        const std::string types = f.value("file_types", "");
        const bool markups = types.find("mrk.json") != std::string::npos;
        if (markups) {
            // Slicer writes the markups node as a .mrk.json in LPS, the frame we read.
            out << "    <pointfile fileExtensions=\".mrk.json\" coordinateSystem=\"lps\">\n";
        } else {
            out << "    <geometry type=\"model\" fileExtensions=\".vtk,.vtp,.ply,.stl,.obj\">\n";
        }
        common(out, f, in);
        out << in << "<channel>input</channel>\n" << (markups ? "    </pointfile>\n" : "    </geometry>\n");
    } else if (kind == "output-dir") {
        out << "    <directory>\n";
        common(out, f, in);
        out << "    </directory>\n";
    } else if (kind == "number" || kind == "integer") {
        const char* tag = kind == "number" ? "double" : "integer";
        const double lo = f.value("min", 0.0), hi = f.value("max", 0.0);
        const double step = kind == "integer" ? 1.0 : std::min(0.1, std::pow(10.0, std::floor(std::log10(std::max(hi - lo, 1e-300))) - 3));
        out << "    <" << tag << ">\n";
        common(out, f, in);
        if (!def.empty()) out << in << "<default>" << escaped(def) << "</default>\n";
        out << in << "<constraints>\n"
            << in << "  <minimum>" << number(lo) << "</minimum>\n"
            << in << "  <maximum>" << number(hi) << "</maximum>\n"
            << in << "  <step>" << number(step) << "</step>\n"
            << in << "</constraints>\n"
            << "    </" << tag << ">\n";
    } else if (kind == "choice") {
        out << "    <string-enumeration>\n";
        common(out, f, in);
        if (!def.empty()) out << in << "<default>" << escaped(def) << "</default>\n";
        for (const auto& c : f["choices"]) out << in << "<element>" << escaped(c.get<std::string>()) << "</element>\n";
        out << "    </string-enumeration>\n";
    } else if (kind == "switch") {
        out << "    <boolean>\n";
        common(out, f, in);
        out << in << "<default>false</default>\n    </boolean>\n";
    } else {
        out << "    <string>\n";
        common(out, f, in);
        if (!def.empty()) out << in << "<default>" << escaped(def) << "</default>\n";
        out << "    </string>\n";
    }
}

}  // namespace

std::string moduleSemXml(const Json& d, const std::string& version) {
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<executable>\n"
        << "  <category>Surgery Planning</category>\n"
        << "  <title>" << escaped(d.value("title", d.value("module", ""))) << "</title>\n"
        << "  <description>" << escaped(d.value("description", "")) << "</description>\n"
        << "  <version>" << escaped(version) << "</version>\n"
        << "  <documentation-url></documentation-url>\n"
        << "  <license>see the surgery-planner project's license</license>\n"
        << "  <contributor>surgery-planner</contributor>\n";
    // Required flags and files first, then the settings, then what the run returns.
    out << "  <parameters>\n    <label>Inputs and outputs</label>\n"
           "    <description>The model, its markups and the output folder</description>\n";
    for (const auto& f : d["flags"]) {
        const std::string kind = f.value("kind", "");
        if (f.value("required", false) || kind == "input-file" || kind == "output-dir") parameter(out, f);
    }
    out << "  </parameters>\n  <parameters advanced=\"true\">\n    <label>Settings</label>\n"
           "    <description>Units, ranges and defaults as planner-cli run "
        << escaped(d.value("module", "")) << " --help gives them</description>\n";
    for (const auto& f : d["flags"]) {
        const std::string kind = f.value("kind", "");
        if (!(f.value("required", false) || kind == "input-file" || kind == "output-dir")) parameter(out, f);
    }
    out << "    <string-enumeration hidden=\"true\">\n      <name>progress</name>\n      <longflag>progress</longflag>\n"
           "      <label>Progress</label>\n      <description>progress lines as Slicer reads them</description>\n"
           "      <default>slicer</default>\n      <element>slicer</element>\n    </string-enumeration>\n"
           "  </parameters>\n";
    if (d.contains("returns") && !d["returns"].empty()) {
        out << "  <parameters>\n    <label>Results</label>\n    <description>From report.json (docs/REPORT.md)</description>\n";
        for (const auto& r : d["returns"]) {
            const std::string unit = r.value("unit", "");
            std::string l = r.value("name", "");
            out << "    <double>\n      <name>" << identifier(l) << "</name>\n      <label>" << escaped(l)
                << (unit.empty() ? "" : " (" + escaped(unit) + ")") << "</label>\n      <description>"
                << escaped(r.value("help", "")) << "</description>\n      <channel>output</channel>\n    </double>\n";
        }
        out << "  </parameters>\n";
    }
    out << "</executable>\n";
    return out.str();
}

std::string returnParameters(const Json& d, const Json& report) {
    std::ostringstream out;
    if (!d.contains("returns")) return "";
    for (const auto& r : d["returns"]) {
        const Json* v = &report;
        std::istringstream path(r.value("report_key", ""));
        for (std::string key; v && std::getline(path, key, '.');)
            v = v->is_object() && v->contains(key) ? &(*v)[key] : nullptr;
        if (!v || !v->is_number()) continue;
        out << identifier(r.value("name", "")) << " = " << number(v->get<double>()) << "\n";
    }
    return out.str();
}

}  // namespace planner::cli

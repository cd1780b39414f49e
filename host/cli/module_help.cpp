#include "module_help.h"

#include <cstdio>
#include <sstream>

namespace planner::cli {

const char* const kExitCodesText =
    "exit codes: 0 done, 1 refused input (a file or value the module cannot use), 2 usage error (unknown,\n"
    "  repeated or malformed flag, a value out of range), 3 not converged (an iteration or time limit was\n"
    "  reached; the message says which), 4 internal error (a bug or a crash; details on stderr)\n";

namespace {

std::string number(const Json& v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v.get<double>());
    return text;
}

// "FILE", "DIR", "mm|cm|dm|m", "MM", ... : what follows the flag's name in the usage.
std::string placeholder(const Json& f) {
    const std::string kind = f.value("kind", "");
    if (kind == "input-file") return "FILE";
    if (kind == "output-dir") return "DIR";
    if (kind == "switch") return "";
    if (kind == "choice") {
        std::string s;
        for (const auto& c : f["choices"]) s += (s.empty() ? "" : "|") + c.get<std::string>();
        return s;
    }
    if (kind == "integer") return "N";
    if (kind == "number") {
        std::string unit = f.value("unit", "");
        for (char& c : unit)
            if (c == '/' || c == ' ') c = '_';
        return unit.empty() ? "X" : [&] {
            for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
            return unit;
        }();
    }
    return "TEXT";
}

}  // namespace

std::string moduleHelpText(const Json& d) {
    const std::string module = d.value("module", "");
    std::ostringstream out;
    out << "planner-cli run " << module << ": " << d.value("description", "") << "\n\nusage: planner-cli run " << module;
    for (const auto& f : d["flags"])
        if (f.value("required", false)) out << " --" << f["name"].get<std::string>() << " " << placeholder(f);
    out << " [flags]\n\nflags (--name value or --name=value, each at most once):\n";
    for (const auto& f : d["flags"]) {
        std::string head = "  --" + f["name"].get<std::string>();
        const std::string p = placeholder(f);
        if (!p.empty()) head += " " + p;
        std::string facts;
        auto add = [&](const std::string& s) { facts += (facts.empty() ? "" : ", ") + s; };
        if (f.value("required", false)) add("required");
        if (f.contains("unit")) add(f["unit"].get<std::string>());
        if (f.contains("min")) add(number(f["min"]) + ".." + number(f["max"]));
        if (f.contains("default") && !f.value("required", false)) add("default " + f["default"].get<std::string>());
        if (f.contains("file_types")) add(f["file_types"].get<std::string>());
        out << head;
        if (head.size() < 34) out << std::string(34 - head.size(), ' ');
        else out << "\n" << std::string(34, ' ');
        out << f.value("help", "");
        if (!facts.empty()) out << " [" << facts << "]";
        out << "\n";
    }
    out << "\nplanner-cli's own flags: --timeout-s S (stop a run that takes longer, default 7200 s), --help, --xml\n"
           "(3D Slicer's Execution Model description), --progress text|slicer|none (default text, on stderr;\n"
           "slicer: <filter-progress> lines on stdout), --returnparameterfile FILE (the results as name = value).\n"
           "stdout: only JSON (the export's {out, files, report}); messages and progress go to stderr.\n"
        << kExitCodesText;
    return out.str();
}

}  // namespace planner::cli

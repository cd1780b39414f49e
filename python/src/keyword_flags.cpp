#include "keyword_flags.h"

#include <algorithm>
#include <cmath>

namespace planner::python {
namespace {

std::string pythonName(std::string flagName) {
    std::replace(flagName.begin(), flagName.end(), '-', '_');
    return flagName;
}

std::string keywordList(const std::vector<sdk::CliFlag>& table) {
    std::string list;
    for (const auto& f : table)
        if (isKeywordFlag(f)) list += (list.empty() ? "" : ", ") + pythonName(f.name);
    return list;
}

bool isOnOff(const sdk::CliFlag& flag) {
    return flag.kind == sdk::CliFlagKind::Choice && std::count(flag.choices.begin(), flag.choices.end(), "on") &&
           std::count(flag.choices.begin(), flag.choices.end(), "off");
}

}  // namespace

bool isKeywordFlag(const sdk::CliFlag& flag) {
    return !flag.param.empty() && flag.kind != sdk::CliFlagKind::Switch && flag.kind != sdk::CliFlagKind::InputFile &&
           flag.kind != sdk::CliFlagKind::OutputDir;
}

std::string flagText(py::handle value, const std::string& name, bool onOff, const char* function) {
    if (PyBool_Check(value.ptr())) {
        const bool on = value.ptr() == Py_True;
        return onOff ? (on ? "on" : "off") : (on ? "true" : "false");
    }
    if (PyUnicode_Check(value.ptr())) return value.cast<std::string>();
    if (PyLong_Check(value.ptr()) || (PyIndex_Check(value.ptr()) && !PyFloat_Check(value.ptr())))
        return std::string(py::str(py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()))));
    if (PyFloat_Check(value.ptr()) || py::hasattr(value, "__float__")) {
        const double v = py::float_(py::reinterpret_borrow<py::object>(value));
        if (std::isnan(v)) return "nan";
        if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
        return Json(v).dump();  // the shortest text that reads back as this very double
    }
    throw py::type_error(std::string(function) + "(): " + name + " must be a number or text, not " +
                         std::string(py::str(py::type::handle_of(value).attr("__name__"))));
}

Json flagsFromKeywords(const py::kwargs& keywords, const std::vector<sdk::CliFlag>& table, const char* function) {
    Json flags = Json::object();
    for (const auto& [key, value] : keywords) {
        const std::string name = key.cast<std::string>();
        std::string flagName = name;
        std::replace(flagName.begin(), flagName.end(), '_', '-');
        const sdk::CliFlag* flag = sdk::findCliFlag(table, flagName);
        if (!flag || !isKeywordFlag(*flag) || name.find('-') != std::string::npos)
            throw py::type_error(std::string(function) + "() got an unexpected keyword argument '" + name +
                                 "' (its parameters: " + keywordList(table) + ")");
        flags[flagName] = flagText(value, name, isOnOff(*flag), function);
    }
    return flags;
}

Json keywordTable(const std::vector<sdk::CliFlag>& table) {
    std::vector<sdk::CliFlag> keywords;
    for (const auto& f : table)
        if (isKeywordFlag(f)) keywords.push_back(f);
    Json out = sdk::cliFlagsJson("", "", "", keywords)["flags"];
    for (auto& f : out) {
        f["flag"] = "--" + f["name"].get<std::string>();
        f["name"] = pythonName(f["name"].get<std::string>());
        f.erase("required");
    }
    return out;
}

}  // namespace planner::python

#pragma once
// A module's parameters as Python keyword arguments, from its planner-cli flag table (the one
// table: modules/*/logic/cli_flags.cpp): the flag's name with '_' for '-' (`time_budget_s` is
// --time-budget-s), its unit and range; the values go to the module as the CLI's text, so the
// module's own check (cliParameters -> applyParameters) accepts and refuses them as it does
// on the command line, with the same message.
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "planner/json.h"
#include "planner/sdk/cli_flags.h"

namespace planner::python {

namespace py = pybind11;

// The flags that are keyword arguments: a parameter (params.set key), not a switch, not a file.
bool isKeywordFlag(const sdk::CliFlag& flag);

// {flag name: text} for the keywords; TypeError naming `function` for a keyword that is none of
// its parameters (with the list), or a value that is not text, a number or a bool (True/False
// are on/off for the on/off choices).
Json flagsFromKeywords(const py::kwargs& keywords, const std::vector<sdk::CliFlag>& table, const char* function);

// The text planner-cli would be given for `value` ("10", "0.1", "nan", "on"); `onOff`: True and
// False are "on" and "off". TypeError naming `function` and `name` for anything but text, a
// number or a bool.
std::string flagText(py::handle value, const std::string& name, bool onOff, const char* function);

// [{name, flag, kind, unit, min, max, choices, default, help}] of the keyword flags.
Json keywordTable(const std::vector<sdk::CliFlag>& table);

}  // namespace planner::python

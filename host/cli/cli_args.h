#pragma once
// The flags of `planner-cli run MODULE --flag value ...`, parsed strictly and purely (no I/O, no
// exceptions out), so that it can be tested and fuzzed on its own.
//   --name value      a value (one that does not start with "--"; "-5" is a value)
//   --name=value      the same; the value may start with "--"
//   --name            followed by another flag or by nothing: the switch "true"
// A name is [a-z0-9] and inner '-'. A repeated flag, a bare word, "--", "--=x", "--name=" and
// "--name ''" (an empty value) are errors.
#include <map>
#include <string>
#include <vector>

namespace planner::cli {

struct FlagParse {
    bool ok = false;
    std::map<std::string, std::string> flags;  // name (without "--") -> value
    std::string error;                         // when !ok: for the user, names the argument
};

FlagParse parseFlagArgs(const std::vector<std::string>& args);

// planner-cli's own flag `--NAME value` or `--NAME=value` (e.g. --timeout-s), taken out of a
// module's flags before the module sees them. `value` is empty when the flag is absent; given
// twice or without a value it is an error. `rest` is `args` without it.
struct HostFlag {
    bool ok = false;
    std::string value;
    std::vector<std::string> rest;
    std::string error;
};

HostFlag takeHostFlag(const std::vector<std::string>& args, const std::string& name);

}  // namespace planner::cli

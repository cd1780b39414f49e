#include "cli_args.h"

namespace planner::cli {
namespace {

bool validName(const std::string& name) {
    if (name.empty() || name.size() > 64 || name.front() == '-' || name.back() == '-') return false;
    for (char c : name)
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-')) return false;
    return true;
}

std::string shown(const std::string& arg) { return "'" + (arg.size() > 60 ? arg.substr(0, 60) + "..." : arg) + "'"; }

}  // namespace

FlagParse parseFlagArgs(const std::vector<std::string>& args) {
    FlagParse out;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (arg.rfind("--", 0) != 0) {
            out.error = "unexpected argument " + shown(arg) + " (flags are --name value or --name=value)";
            return out;
        }
        std::string name = arg.substr(2), value;
        const auto eq = name.find('=');
        const bool inlineValue = eq != std::string::npos;
        if (inlineValue) {
            value = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        if (!validName(name)) {
            out.error = "not a flag: " + shown(arg) + " (flags are --name value or --name=value)";
            return out;
        }
        if (inlineValue && value.empty()) {
            out.error = "--" + name + "= needs a value after '='";
            return out;
        }
        if (!inlineValue) {
            if (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0) {
                value = args[++i];
                // As --name= is: an empty value is no value (and would not read back the same).
                if (value.empty()) {
                    out.error = "--" + name + " needs a value (it is given an empty one)";
                    return out;
                }
            } else {
                value = "true";
            }
        }
        if (!out.flags.emplace(name, value).second) {
            out.error = "--" + name + " is given more than once";
            return out;
        }
    }
    out.ok = true;
    return out;
}

HostFlag takeHostFlag(const std::vector<std::string>& args, const std::string& name) {
    HostFlag out;
    const std::string flag = "--" + name;
    bool seen = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        const bool inlineValue = arg.rfind(flag + "=", 0) == 0;
        if (arg != flag && !inlineValue) {
            out.rest.push_back(arg);
            continue;
        }
        if (seen) {
            out.error = flag + " is given more than once";
            return out;
        }
        seen = true;
        if (inlineValue) {
            out.value = arg.substr(flag.size() + 1);
        } else if (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0) {
            out.value = args[++i];
        }
        if (out.value.empty()) {
            out.error = flag + " needs a value";
            return out;
        }
    }
    out.ok = true;
    return out;
}

}  // namespace planner::cli

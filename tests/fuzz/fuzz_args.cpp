// libFuzzer harness: bytes as planner-cli's arguments after `run MODULE` (NUL separates them, as
// no argument can hold one), through the pure flag parser (host/cli/cli_args.h). Beyond "no
// crash" it checks what the parser promises: an accepted parse has valid names and non-empty
// values and reads back the same from --name=value; a refusal says why, briefly; taking
// --timeout-s out keeps every other argument in order.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli_args.h"

namespace {

void check(bool condition) {
    if (!condition) std::abort();
}

bool validName(const std::string& n) {
    if (n.empty() || n.size() > 64 || n.front() == '-' || n.back() == '-') return false;
    for (char c : n)
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-')) return false;
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> args;
    std::string current;
    for (std::size_t i = 0; i < size; ++i) {
        if (data[i] == 0) {
            args.push_back(current);
            current.clear();
        } else {
            current.push_back(static_cast<char>(data[i]));
        }
    }
    if (size > 0) args.push_back(current);

    const planner::cli::FlagParse parsed = planner::cli::parseFlagArgs(args);
    if (parsed.ok) {
        check(parsed.error.empty());
        check(parsed.flags.size() <= args.size());
        std::vector<std::string> again;
        for (const auto& [name, value] : parsed.flags) {
            check(validName(name));
            check(!value.empty());
            again.push_back("--" + name + "=" + value);
        }
        const planner::cli::FlagParse reread = planner::cli::parseFlagArgs(again);
        check(reread.ok && reread.flags == parsed.flags);
    } else {
        check(!parsed.error.empty());
        check(parsed.error.size() < 400);  // arguments are quoted cut to 60 characters
    }

    const planner::cli::HostFlag taken = planner::cli::takeHostFlag(args, "timeout-s");
    if (taken.ok) {
        std::size_t used = args.size() - taken.rest.size();
        check(taken.value.empty() ? used == 0 : (used == 1 || used == 2));
        for (const auto& a : taken.rest) check(a != "--timeout-s" && a.rfind("--timeout-s=", 0) != 0);
        // The others, in their order.
        std::size_t k = 0;
        for (const auto& a : args)
            if (k < taken.rest.size() && a == taken.rest[k]) ++k;
        check(k == taken.rest.size());
    } else {
        check(!taken.error.empty());
    }
    return 0;
}

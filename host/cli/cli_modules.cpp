#include <iostream>

#include "cli.h"
#include "planner/host/module_library.h"
#include "planner/json.h"

namespace planner::cli {

int listModules(const Args& args) {
    if (args.size() > 1 || (args.size() == 1 && args[0] != "--json"))
        throw UsageError("usage: planner-cli modules [--json] (unexpected '" + args.back() + "')");
    const bool json = !args.empty();
    const auto results = host::discoverModules(host::moduleSearchPath(executableDir()));
    Json out = Json::array();
    for (const auto& r : results) {
        out.push_back({{"ok", r.ok}, {"path", r.descriptor.path}, {"id", r.descriptor.id}, {"name", r.descriptor.name},
                       {"version", r.descriptor.version}, {"abi_version", r.descriptor.abiVersion}, {"message", r.message}});
    }
    if (json) {
        std::cout << out.dump(2) << "\n";
        return 0;
    }
    if (results.empty()) std::cout << "no modules found\n";
    for (const auto& r : results) {
        if (r.ok)
            std::cout << r.descriptor.id << "\t" << r.descriptor.version << "\tABI " << host::abiVersionText(r.descriptor.abiVersion) << "\t"
                      << r.descriptor.name << "\t" << r.descriptor.path << "\n";
        else
            std::cout << "REFUSED\t" << r.message << "\n";
    }
    return 0;
}

int probeLibrary(const Args& args) {
    if (args.size() != 1) {
        std::cerr << "usage: planner-cli probe LIBRARY.so\n";
        return 2;
    }
    const auto r = host::probeOutOfProcess(args[0]);
    if (!r.ok) {
        std::cout << r.message << "\n";
        return 1;
    }
    std::cout << r.descriptor.id << "\t" << r.descriptor.version << "\tABI " << host::abiVersionText(r.descriptor.abiVersion) << "\tok\n";
    return 0;
}

}  // namespace planner::cli

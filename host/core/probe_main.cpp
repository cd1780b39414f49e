// planner-module-probe LIBRARY: runs a module's lifecycle and reports each stage on stdout.
// Started by the host in a child process so that a crashing module cannot take it down.
#include <cstdio>
#include <iostream>

#include "probe_protocol.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: planner-module-probe LIBRARY.so\n";
        return 2;
    }
    return planner::host::probeInThisProcess(argv[1], [](const std::string& line) { std::cout << line << std::endl; });
}

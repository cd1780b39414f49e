// planner-module-probe [--verdict-fd N] LIBRARY: runs a module's lifecycle and reports each
// stage. Started by the host in a child process so that a crashing module cannot take it down.
// With --verdict-fd the report goes to that descriptor only (the host reads it there, apart from
// whatever the module prints on stdout and stderr); without it, to stdout, for a person.
#include <fcntl.h>

#include <cstdlib>
#include <iostream>
#include <string>

#include "planner/host/child_process.h"
#include "probe_protocol.h"

int main(int argc, char** argv) {
    int fd = -1;
    const char* library = nullptr;
    if (argc == 4 && std::string(argv[1]) == "--verdict-fd") {
        char* end = nullptr;
        const long n = std::strtol(argv[2], &end, 10);
        if (end == argv[2] || *end != '\0' || n < 0 || n > 1024) {
            std::cerr << "planner-module-probe: bad --verdict-fd '" << argv[2] << "'\n";
            return 2;
        }
        fd = static_cast<int>(n);
        fcntl(fd, F_SETFD, FD_CLOEXEC);  // not inherited by what the module may start
        library = argv[3];
    } else if (argc == 2) {
        library = argv[1];
    } else {
        std::cerr << "usage: planner-module-probe [--verdict-fd N] LIBRARY.so\n";
        return 2;
    }
    if (fd < 0)
        return planner::host::probeInThisProcess(library, [](const std::string& line) { std::cout << line << std::endl; });
    return planner::host::probeInThisProcess(library, [fd](const std::string& line) { planner::host::writeWholeLine(fd, line); });
}

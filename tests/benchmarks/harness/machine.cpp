#include "machine.h"

#include <fstream>
#include <thread>

namespace planner::bench {

std::string machineSummary() {
    std::string cpu = "unknown CPU";
    std::ifstream info("/proc/cpuinfo");
    for (std::string line; std::getline(info, line);) {
        if (line.rfind("model name", 0) == 0) {
            cpu = line.substr(line.find(':') + 2);
            break;
        }
    }
    std::string summary = std::to_string(std::thread::hardware_concurrency()) + " cores, " + cpu + ", " +
                          PLANNER_BUILD_TYPE + " build";
#if defined(__VERSION__)
    summary += ", gcc " __VERSION__;
#endif
    return summary;
}

}  // namespace planner::bench

// libFuzzer harness: bytes as a script of module commands (planner-cli run SCRIPT.json).
#include <cstdint>
#include <stdexcept>
#include <string>

#include "planner/host/script_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const planner::Json script = planner::host::parseScript(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
        // What the runner reads next must not throw past the checks above.
        (void)script["module"].get<std::string>();
        (void)script["steps"].size();
    } catch (const std::runtime_error&) {
    }
    return 0;
}

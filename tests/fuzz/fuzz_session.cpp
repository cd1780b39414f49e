// libFuzzer harness: bytes as a session file. Built with FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION,
// which skips the checksum comparison (it would refuse nearly every mutation before the parser).
#include <cstdint>
#include <cstdlib>
#include <string>

#include "session_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const auto session = planner::session::parseSession(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
        for (const auto& m : session.models)
            if (m.mesh.V.cols() != 3 || m.mesh.F.cols() != 3) std::abort();
    } catch (const planner::session::SessionError&) {
    }
    return 0;
}

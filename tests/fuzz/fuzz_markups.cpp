// libFuzzer harness: bytes as a 3D Slicer markups file (.mrk.json).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "planner/geometry/markups.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const auto markups = planner::geometry::parseMarkups(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
        for (const auto& p : markups.points)
            if (!p.positionMm.allFinite()) std::abort();  // the reader promises finite positions
        // What we write we read back.
        planner::geometry::parseMarkups(planner::geometry::markupsToJson(markups), "fuzz-again");
    } catch (const planner::geometry::MarkupsError&) {
    }
    return 0;
}

// libFuzzer harness: bytes as a .vtk file (VTK's own reader) through planner::io::readMesh.
#include "fuzz_mesh_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return planner::fuzz::readMeshBytes(data, size, "vtk");
}

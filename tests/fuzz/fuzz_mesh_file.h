#pragma once
// The mesh readers take a path (assimp opens files itself), so each input is written to a file
// of the harness's own in /dev/shm (or $TMPDIR) and read through the public readMesh.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "planner/io/mesh_io.h"

namespace planner::fuzz {

inline std::string scratchFile(const std::string& extension) {
    std::error_code ec;
    const char* tmp = std::getenv("TMPDIR");
    const std::filesystem::path dir = std::filesystem::is_directory("/dev/shm", ec) ? "/dev/shm" : (tmp ? tmp : "/tmp");
    return (dir / ("planner-fuzz-" + std::to_string(::getpid()) + "." + extension)).string();
}

// Any input ends in a mesh or a MeshFileError; anything else (a crash, a sanitizer report,
// another exception) is a finding.
inline int readMeshBytes(const std::uint8_t* data, std::size_t size, const std::string& extension) {
    static const std::string path = scratchFile(extension);
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    try {
        const io::ImportedMesh mesh = io::readMesh(path, io::ImportOptions{LengthUnit::Millimetre, 1.0, true});
        // What a mesh promises its users: every index names a vertex.
        const auto vertices = mesh.mesh.V.rows();
        for (Eigen::Index i = 0; i < mesh.mesh.F.size(); ++i)
            if (mesh.mesh.F.data()[i] < 0 || mesh.mesh.F.data()[i] >= vertices) std::abort();
    } catch (const io::MeshFileError&) {
    }
    return 0;
}

}  // namespace planner::fuzz

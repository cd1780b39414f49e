#include <cmath>

#include "mesh_io_detail.h"

namespace planner::io::detail {

void validateMesh(const std::string& name, const TriMesh& mesh) {
    if (mesh.F.rows() == 0) throw MeshFileError(name + ": has no triangles");
    for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
        const auto row = mesh.V.row(v);
        if (row.allFinite()) continue;
        const bool hasNan = row.array().isNaN().any();
        throw MeshFileError(name + ": vertex " + std::to_string(v) + " has " +
                            (hasNan ? "a NaN" : "an infinite") + " coordinate (" +
                            formatExact(row(0)) + ", " + formatExact(row(1)) + ", " +
                            formatExact(row(2)) + ")");
    }
    const auto vertexCount = mesh.V.rows();
    for (Eigen::Index t = 0; t < mesh.F.rows(); ++t)
        for (int c = 0; c < 3; ++c) {
            const int index = mesh.F(t, c);
            if (index < 0 || index >= vertexCount)
                throw MeshFileError(name + ": triangle " + std::to_string(t) + " refers to vertex " +
                                    std::to_string(index) + ", but there are only " +
                                    std::to_string(vertexCount) + " vertices");
        }
}

}  // namespace planner::io::detail

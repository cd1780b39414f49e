#include <array>
#include <cmath>

#include "mesh_io_detail.h"
#include "planner/geometry/area.h"
#include "planner/geometry/is_closed_manifold.h"
#include "planner/geometry/orientation.h"
#include "planner/geometry/triangle_defects.h"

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

void warnOfTriangleDefects(const std::string& name, const TriMesh& mesh, std::vector<std::string>& warnings) {
    const geometry::TriangleDefects d = geometry::findTriangleDefects(mesh.V, mesh.F);
    const auto some = [](int n, const char* what) {
        return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
    };
    if (d.repeatedCorner > 0)
        warnings.push_back(name + ": " + some(d.repeatedCorner, "degenerate triangle") +
                           " with a corner repeated (e.g. triangle " + std::to_string(d.firstRepeatedCorner) +
                           "): an outline around one is refused; repair the scan (e.g. MeshLab: Remove Zero Area "
                           "Faces) or outline elsewhere");
    if (d.zeroArea > 0)
        warnings.push_back(name + ": " + some(d.zeroArea, "degenerate triangle") +
                           " of no area, corners on a line (e.g. triangle " + std::to_string(d.firstZeroArea) +
                           "): inside a region it stays as thin in the result; MeshLab: Remove Zero Area Faces "
                           "repairs it");
    if (d.duplicate > 0)
        warnings.push_back(name + ": " + some(d.duplicate, "duplicate triangle") +
                           " on the same three vertices as another (e.g. triangle " +
                           std::to_string(d.firstDuplicate) + " repeats triangle " + std::to_string(d.duplicateOf) +
                           "): an outline around one is refused; repair the scan (e.g. MeshLab: Remove Duplicate "
                           "Faces) or outline elsewhere");
}

void orientOutward(const std::string& name, TriMesh& mesh, std::vector<std::string>& warnings) {
    std::array<int, 2> edge{};
    const int flips = geometry::inconsistentEdges(mesh.F, &edge);
    if (flips > 0)
        throw MeshFileError(name + ": its triangles do not face one way: " + std::to_string(flips) +
                            " edges (e.g. between vertices " + std::to_string(edge[0]) + " and " +
                            std::to_string(edge[1]) +
                            ") join triangles facing opposite ways, so the surface has no inside and "
                            "outside; re-orient the scan's faces coherently (e.g. MeshLab: Re-Orient "
                            "all faces coherently) and load it again");
    // Only a closed surface says for certain where its inside is: its signed volume is then
    // negative.
    const double size = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
    if (geometry::isClosedManifold(mesh)) {
        if (geometry::outwardFlux(mesh.V, mesh.F) < -1e-9 * size * size * size) {
            mesh.F.col(1).swap(mesh.F.col(2));
            warnings.push_back(name + ": its triangles faced inward (the scan was inside out); they were turned "
                                      "to face outward");
        }
        return;
    }
    // An open scan (a face from a 3D photo system) tells its outside only by its shape. Its
    // size-free flux (outwardFlux / area^1.5, + for a surface that bulges the way it faces) was
    // measured (tests/broad/open_scan_facing.py) at +0.12 to +0.27 for whole open faces and down
    // to -0.051 for outward crops 15-50 mm around the clinical sites (the tear trough, the
    // nasolabial fold): below kInwardOpenFlux, well clear of both, the scan faces inward. That
    // holds for scans (thousands of triangles); a small surface with a flap (a square and one
    // raised triangle) reads as inward too, so below kScanTriangles nothing is judged. A small
    // crop turned inward may stay above the threshold, undetected.
    constexpr double kInwardOpenFlux = -0.085;
    constexpr Eigen::Index kScanTriangles = 1000;
    const double area = geometry::surfaceArea(mesh);
    if (mesh.F.rows() >= kScanTriangles && area > 0 &&
        geometry::outwardFlux(mesh.V, mesh.F) / std::pow(area, 1.5) < kInwardOpenFlux) {
        mesh.F.col(1).swap(mesh.F.col(2));
        warnings.push_back(name + ": this open scan faces inward (its shape bulges against its triangles' normals); "
                                  "its triangles were turned to face outward");
    }
}

}  // namespace planner::io::detail

#pragma once
// Angle-weighted pseudo-normals (Bærentzen & Aanæs 2005): the normal of every feature a closest
// point can land on (a triangle's interior, an edge, a vertex), such that the sign of
// (p - closest) · normal says on which side of a closed, outward-oriented surface p lies.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::geometry {

struct PseudoNormals {
    Vertices face;    // #F x 3 unit face normals (zero for a degenerate triangle)
    Vertices vertex;  // #V x 3 unit angle-weighted vertex normals (zero for an unused vertex)
    // Unit normal of each undirected edge (the sum of its triangles' normals), keyed by
    // edgeKey(a, b); and how many triangles use it (1: an open boundary edge).
    std::unordered_map<std::uint64_t, Vec3> edge;
    std::unordered_map<std::uint64_t, int> edgeUses;
    std::vector<char> vertexOnBoundary;  // #V: 1 when the vertex ends an open boundary edge

    static std::uint64_t edgeKey(int a, int b) {
        const auto lo = static_cast<std::uint64_t>(a < b ? a : b), hi = static_cast<std::uint64_t>(a < b ? b : a);
        return (hi << 32) | lo;
    }
};

// Pseudo-normals of every triangle, edge and vertex of `mesh` (V #V x 3, F #F x 3).
PLANNER_API PseudoNormals pseudoNormals(const TriMesh& mesh);

}  // namespace planner::geometry

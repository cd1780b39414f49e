#pragma once
// Private to the geometry sources: a triangle mesh for local remeshing, with the three
// operations of isotropic remeshing (edge split, edge collapse, edge flip) kept consistent
// with the vertex -> triangle lists. Triangles keep their orientation; removed triangles stay
// in F as dead rows (dead[t]) so that indices stay stable while remeshing; removed vertices are
// flagged (gone[v]). Validity checks (link condition, normals, constraints) are the caller's.
#include <array>
#include <vector>

#include "planner/mesh.h"

namespace planner::geometry::detail {

class BandMesh {
public:
    explicit BandMesh(const TriMesh& mesh);

    std::vector<Vec3> V;
    std::vector<std::array<int, 3>> F;
    std::vector<std::vector<int>> vt;  // vertex -> live triangles touching it
    std::vector<char> dead;            // triangle removed
    std::vector<char> gone;            // vertex removed
    std::vector<char> inside;          // triangle label (the region), carried by every operation
    std::vector<char> zone;            // triangle may be changed

    int vertexCount() const { return static_cast<int>(V.size()); }
    // Live triangles that have both u and v (2 on a manifold edge, 1 on the open boundary).
    std::vector<int> trianglesWithEdge(int u, int v) const;
    // The vertex of triangle t that is neither u nor v.
    int opposite(int t, int u, int v) const;
    // The vertices joined to v by an edge, sorted.
    std::vector<int> neighbours(int v) const;
    // Splits edge u-v at p (both triangles); returns the new vertex.
    int splitEdge(int u, int v, const Vec3& p);
    // Removes vertex `from` by moving it onto `to` (edge from-to): the triangles on the edge die.
    void collapse(int from, int to);
    // Replaces the edge u-v (two triangles) by the other diagonal of their quad.
    void flip(int u, int v);
    Vec3 normal(int t) const;      // unit normal (zero for a degenerate triangle)
    double minAngle(int t) const;  // radians
    double length(int u, int v) const { return (V[static_cast<size_t>(u)] - V[static_cast<size_t>(v)]).norm(); }
};

// Smallest angle of triangle (a, b, c), radians (0 for a degenerate one).
double minAngle(const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace planner::geometry::detail

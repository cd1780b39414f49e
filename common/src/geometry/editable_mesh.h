#pragma once
// Private to the geometry sources: a triangle mesh that can be split in place (edge and
// triangle splits that keep it conforming and keep every triangle's orientation), with the
// vertex-to-triangle lists kept up to date. Used to cut region boundaries and to refine.
#include <array>
#include <vector>

#include "planner/mesh.h"

namespace planner::geometry::detail {

class EditableMesh {
public:
    explicit EditableMesh(const TriMesh& mesh);

    std::vector<Vec3> V;
    std::vector<std::array<int, 3>> F;
    std::vector<std::vector<int>> vt;  // vertex -> triangles touching it
    std::vector<int> parent;          // triangle -> the input triangle it was cut from

    int vertexCount() const { return static_cast<int>(V.size()); }
    int triangleCount() const { return static_cast<int>(F.size()); }
    // Triangles that have both u and v (2 on a manifold edge, 1 on the open boundary).
    std::vector<int> trianglesWithEdge(int u, int v) const;
    // Inserts a vertex at p on edge u-v (p should lie on the edge) and splits the triangles on
    // both sides; returns the new vertex. Row t of a split triangle keeps the half at F's first
    // vertex side; the other half is appended.
    int splitEdge(int u, int v, const Vec3& p);
    // Inserts a vertex at p inside triangle t and splits it in three; returns the new vertex.
    int splitTriangle(int t, const Vec3& p);
    Vec3 normal(int t) const;  // unit normal (zero for a degenerate triangle)
    double area(int t) const;
    TriMesh toTriMesh() const;

private:
    void replaceInList(int vertex, int oldTriangle, int newTriangle);
};

}  // namespace planner::geometry::detail

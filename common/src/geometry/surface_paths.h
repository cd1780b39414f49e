#pragma once
// Private to the geometry sources: paths between two vertices of an EditableMesh.
#include <vector>

#include "editable_mesh.h"

namespace planner::geometry::detail {

// A point of a path: a vertex, or a point strictly inside edge (u, v).
struct PathPoint {
    int vertex = -1;
    int u = -1, v = -1;
    Vec3 position = Vec3::Zero();
};

// The curve where the plane through vertices `from`, `to` and containing `normal` meets the
// surface, walked triangle to triangle from `from` towards `to` (the branch that leaves `from`
// most in the direction of `to`). Vertices closer to the plane than `onPlaneTolerance` count
// as on it (the path goes through them instead of leaving a sliver). Returns false (and leaves
// `path` unspecified) when the walk cannot reach `to`: an open boundary, a non-manifold edge, a
// loop that misses `to`, or a plane that is not defined. On success `path` starts with `from`
// and ends with `to`, and consecutive points share a triangle.
bool planePath(const EditableMesh& mesh, int from, int to, const Vec3& normal, double onPlaneTolerance,
               std::vector<PathPoint>& path);

// Shortest path along edges (Dijkstra, Euclidean edge lengths), from `from` to `to`, both
// included; empty when `to` is unreachable.
std::vector<int> edgePath(const EditableMesh& mesh, int from, int to);

}  // namespace planner::geometry::detail

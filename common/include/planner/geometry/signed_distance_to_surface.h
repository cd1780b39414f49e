#pragma once
// The signed distance from points (typically the vertices of a surface A) to a surface B.
#include <vector>

#include <Eigen/Core>

#include "planner/export.h"
#include "planner/geometry/bvh.h"
#include "planner/geometry/pseudo_normals.h"
#include "planner/mesh.h"

namespace planner::geometry {

struct SignedDistances {
    Eigen::VectorXd distance;   // #P: signed Euclidean distance to B, B's unit; > 0 outside B (where its normals point)
    Vertices closest;           // #P x 3: the closest point of B
    Eigen::VectorXi triangle;   // #P: the triangle of B it lies in
    // #P: 0 where the closest point lies on B's open boundary and the point is off to the side of
    // it (B does not reach under the point: "outside B's coverage"); such points are left out of
    // statistics. A point on or straight above a boundary edge (within ~2.6° of its normal) is covered.
    std::vector<char> covered;
};

// For every row p of P (#P x 3): the closest point c of B's triangles (a TriangleBvh), and the
// distance |p - c| signed by the angle-weighted pseudo-normal of the feature c lies on (the
// triangle's interior, an edge, a vertex): sign((p - c) · n). On a closed, outward-oriented B
// the sign is exact (Bærentzen & Aanæs); on an open B it is the side of the nearby sheet.
// `tree` must be built on `b`, `normals` = pseudoNormals(b). P and B in the same unit.
PLANNER_API SignedDistances signedDistanceToSurface(const Vertices& P, const TriMesh& b, const TriangleBvh& tree,
                                                    const PseudoNormals& normals);
// Builds the tree and the normals of B first.
PLANNER_API SignedDistances signedDistanceToSurface(const Vertices& P, const TriMesh& b);

// The pseudo-normal at a closest point of B (triangle t, barycentric w), and whether that
// feature (an edge used by one triangle, or a vertex of such an edge) is on B's open boundary.
PLANNER_API Vec3 pseudoNormalAt(const TriMesh& b, const PseudoNormals& normals, int triangle, const Vec3& w,
                                bool* onBoundary = nullptr);

}  // namespace planner::geometry

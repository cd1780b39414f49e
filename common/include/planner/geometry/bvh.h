#pragma once
// An axis-aligned bounding-box tree over a mesh's triangles, for closest-point queries
// (snapping markers, Hausdorff distances, the hydrostatic height) and ray casts.
#include <vector>

#include <Eigen/Core>

#include "planner/export.h"
#include "planner/geometry/surface_point.h"
#include "planner/mesh.h"

namespace planner::geometry {

struct ClosestPoint {
    SurfacePoint point;     // triangle = -1 when the tree is empty
    double distance = 0.0;  // Euclidean, in the mesh unit
};

struct RayHit {
    SurfacePoint point;
    double t = 0.0;  // position = origin + t * direction (t in units of |direction|)
};

class PLANNER_API TriangleBvh {
public:
    TriangleBvh() = default;
    // Copies V and F (the tree stays valid when the caller's mesh changes or dies).
    // Median split on the longest axis of the centroids' box, up to 4 triangles a leaf:
    // O(#F log #F) build.
    explicit TriangleBvh(const TriMesh& mesh);

    bool empty() const { return nodes_.empty(); }
    const TriMesh& mesh() const { return mesh_; }

    // The point of the surface closest to `query` (ties: any of them).
    ClosestPoint closestPoint(const Vec3& query) const;
    // The first triangle the ray origin + t·direction, t in [tMin, tMax], hits (both faces
    // count); false when none.
    bool rayCast(const Vec3& origin, const Vec3& direction, RayHit& hit, double tMin = 0.0,
                 double tMax = 1e300) const;
    // Every hit along the ray in [tMin, tMax], sorted by t.
    std::vector<RayHit> rayCastAll(const Vec3& origin, const Vec3& direction, double tMin = 0.0,
                                   double tMax = 1e300) const;

private:
    struct Node {
        Eigen::Vector3d lo, hi;
        int left = -1, right = -1;  // children; -1 in a leaf
        int begin = 0, end = 0;     // range in order_ for a leaf
    };
    int build(int begin, int end, const std::vector<Eigen::Vector3d>& centroids);
    // Calls hit(RayHit) for every triangle the ray meets with t in [tMin, tMax]; `hit` may
    // lower tMax (through the reference) to prune what lies farther.
    template <class OnHit>
    void visitRayHits(const Vec3& origin, const Vec3& direction, double tMin, double& tMax, OnHit&& hit) const;

    TriMesh mesh_;
    std::vector<Node> nodes_;
    std::vector<int> order_;  // triangle indices, leaves own contiguous ranges
};

}  // namespace planner::geometry

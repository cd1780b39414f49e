#pragma once
// The mid-sagittal plane of a face, and reflections across it.
#include "planner/export.h"
#include "planner/geometry/rigid_align_icp.h"
#include "planner/mesh.h"

namespace planner::geometry {

struct Plane {
    Vec3 normal = Vec3::UnitX();  // unit
    double offset = 0.0;          // the plane is {x : normal · x = offset}

    double signedDistance(const Vec3& x) const { return normal.dot(x) - offset; }
    Vec3 reflect(const Vec3& x) const { return x - 2.0 * signedDistance(x) * normal; }
};

// Rows of V (#V x 3) reflected across the plane.
PLANNER_API Vertices reflectPoints(const Vertices& V, const Plane& plane);
// The mesh reflected across the plane, its triangles' corner order reversed so that it keeps
// facing outward (a reflection turns orientation over).
PLANNER_API TriMesh reflectMesh(const TriMesh& mesh, const Plane& plane);

// The plane from pairs of symmetric landmarks (row i of `left` mirrors row i of `right`, both
// #P x 3, P >= 1): its normal is the mean direction right -> left of the pairs, its offset puts
// it through the mean of their midpoints (the least-squares plane when the pairs are symmetric
// up to noise). Throws std::invalid_argument when the counts differ, P = 0, or the pairs give
// no direction (each landmark on its own mirror image).
PLANNER_API Plane mirrorPlaneFromLandmarks(const Vertices& left, const Vertices& right);

struct MirrorPlaneFit {
    Plane plane;
    IcpResult icp;  // of the reflected model onto the model (its RMS is the asymmetry left, mesh unit)
};

// The plane automatically: the model is reflected across a first plane through its centroid
// with normal `axis` (zero vector: the axis of least spread of the vertices, PCA), the reflection
// is aligned onto the model by trimmed point-to-plane ICP (rigid_align_icp.h; `options` as there,
// `excluded` refers to the model's vertices and excludes them and their mirror images), and the
// plane is read back from the composed map x -> T(S0 x), an improper motion: its normal is the
// eigenvector of the symmetric part of its linear part with the most negative eigenvalue, its
// offset half the translation along that normal. Asymmetries (a graft on one side) are kept out
// by the trimming and `excluded`.
PLANNER_API MirrorPlaneFit mirrorPlaneAutomatic(const TriMesh& mesh, const Vec3& axis, IcpOptions options = {});

}  // namespace planner::geometry

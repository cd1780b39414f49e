#include "planner/geometry/signed_distance_to_surface.h"

#include <cmath>
#include <stdexcept>

namespace planner::geometry {

namespace {
// Barycentric weights this small put the closest point on the opposite edge or vertex: the
// closest-point routine clamps to exact zeros there, the tolerance only absorbs rounding.
constexpr double kOnFeature = 1e-12;
// Off-normal angle beyond which a point whose closest point is on the boundary is "beside" B.
constexpr double kCoveredCos = 0.999;
}  // namespace

Vec3 pseudoNormalAt(const TriMesh& b, const PseudoNormals& normals, int triangle, const Vec3& w, bool* onBoundary) {
    int nonzero[3] = {0, 0, 0}, nz = 0;
    for (int k = 0; k < 3; ++k)
        if (w(k) > kOnFeature) nonzero[nz++] = k;
    const int zeros = 3 - nz;
    if (onBoundary) *onBoundary = false;
    if (zeros >= 2) {  // a vertex
        const int v = b.F(triangle, nz == 1 ? nonzero[0] : 0);
        if (onBoundary) *onBoundary = normals.vertexOnBoundary[static_cast<size_t>(v)] != 0;
        return normals.vertex.row(v).transpose();
    }
    if (zeros == 1) {  // an edge
        const int a = b.F(triangle, nonzero[0]), c = b.F(triangle, nonzero[1]);
        const auto key = PseudoNormals::edgeKey(a, c);
        const auto uses = normals.edgeUses.find(key);
        if (onBoundary) *onBoundary = uses != normals.edgeUses.end() && uses->second == 1;
        const auto it = normals.edge.find(key);
        if (it != normals.edge.end()) return it->second;
    }
    return normals.face.row(triangle).transpose();
}

SignedDistances signedDistanceToSurface(const Vertices& P, const TriMesh& b, const TriangleBvh& tree,
                                        const PseudoNormals& normals) {
    if (tree.empty()) throw std::invalid_argument("signedDistanceToSurface: the surface has no triangles");
    SignedDistances out;
    const Eigen::Index n = P.rows();
    out.distance.resize(n);
    out.closest.resize(n, 3);
    out.triangle.resize(n);
    out.covered.assign(static_cast<size_t>(n), 1);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Vec3 p = P.row(i).transpose();
        const ClosestPoint cp = tree.closestPoint(p);
        bool onBoundary = false;
        const Vec3 normal = pseudoNormalAt(b, normals, cp.point.triangle, cp.point.barycentric, &onBoundary);
        const Vec3 offset = p - cp.point.position;
        const double d = offset.norm();
        out.distance(i) = offset.dot(normal) < 0 ? -d : d;
        out.closest.row(i) = cp.point.position.transpose();
        out.triangle(i) = cp.point.triangle;
        if (onBoundary && d > 0 && std::abs(offset.dot(normal)) < kCoveredCos * d) out.covered[static_cast<size_t>(i)] = 0;
    }
    return out;
}

SignedDistances signedDistanceToSurface(const Vertices& P, const TriMesh& b) {
    const TriangleBvh tree(b);
    return signedDistanceToSurface(P, b, tree, pseudoNormals(b));
}

}  // namespace planner::geometry

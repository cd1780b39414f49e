#include "planner/geometry/volume_between_surfaces.h"

#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "planner/geometry/area.h"
#include "planner/geometry/bvh.h"
#include "planner/geometry/edges.h"
#include "planner/geometry/pseudo_normals.h"
#include "planner/geometry/signed_distance_to_surface.h"
#include "planner/geometry/subdivide_midpoint.h"
#include "planner/geometry/volume_between.h"

namespace planner::geometry {

namespace {
// The region's triangles as a mesh of their own, with A's vertex normals carried along.
void extractRegion(const TriMesh& a, const std::vector<int>& triangles, const Vertices& normalsA, TriMesh& region,
                   Vertices& normals) {
    std::unordered_map<int, int> index;
    std::vector<int> used;
    region.F.resize(static_cast<Eigen::Index>(triangles.size()), 3);
    for (size_t k = 0; k < triangles.size(); ++k)
        for (int c = 0; c < 3; ++c) {
            const int v = a.F(triangles[k], c);
            auto [it, inserted] = index.try_emplace(v, static_cast<int>(used.size()));
            if (inserted) used.push_back(v);
            region.F(static_cast<Eigen::Index>(k), c) = it->second;
        }
    region.V.resize(static_cast<Eigen::Index>(used.size()), 3);
    normals.resize(static_cast<Eigen::Index>(used.size()), 3);
    for (size_t i = 0; i < used.size(); ++i) {
        region.V.row(static_cast<Eigen::Index>(i)) = a.V.row(used[i]);
        normals.row(static_cast<Eigen::Index>(i)) = normalsA.row(used[i]);
    }
}
}  // namespace

VolumeBetweenSurfaces volumeBetweenSurfaces(const TriMesh& a, const std::vector<int>& regionTriangles, const TriMesh& b,
                                            const VolumeBetweenOptions& options) {
    if (a.empty() || b.empty()) throw std::invalid_argument("volumeBetweenSurfaces: both surfaces need triangles");
    std::vector<int> triangles = regionTriangles;
    if (triangles.empty())
        for (Eigen::Index t = 0; t < a.F.rows(); ++t) triangles.push_back(static_cast<int>(t));
    for (const int t : triangles)
        if (t < 0 || t >= a.F.rows()) throw std::invalid_argument("volumeBetweenSurfaces: a region triangle is not in the mesh");

    TriMesh region;
    Vertices normals;
    extractRegion(a, triangles, pseudoNormals(a).vertex, region, normals);
    for (int s = 0; s < options.subdivisions; ++s) {
        // New vertices are the midpoints of uniqueEdges(region), in order (subdivide_midpoint.h):
        // their normal is the mean of the edge's ends'.
        const TriMesh finer = subdivideMidpoint(region);
        const auto edges = uniqueEdges(region);
        Vertices finerNormals(finer.V.rows(), 3);
        finerNormals.topRows(region.V.rows()) = normals;
        for (size_t e = 0; e < edges.size(); ++e) {
            Vec3 n = (normals.row(edges[e][0]) + normals.row(edges[e][1])).transpose();
            if (n.squaredNorm() > 0) n.normalize();
            finerNormals.row(region.V.rows() + static_cast<Eigen::Index>(e)) = n.transpose();
        }
        region = finer;
        normals = finerNormals;
    }

    const TriangleBvh tree(b);
    const PseudoNormals normalsB = pseudoNormals(b);
    TriMesh projected = region;
    VolumeBetweenSurfaces out;
    out.samples = static_cast<int>(region.V.rows());
    const double diagonal = (region.V.colwise().maxCoeff() - region.V.colwise().minCoeff()).norm();
    const double limit = options.maxDistance > 0 ? options.maxDistance : 1e300;
    // The nearest hit of the line through p along n, within `reach`; false when it misses.
    auto castLine = [&](const Vec3& p, const Vec3& n, double reach, Vec3& hit) {
        RayHit up, down;
        const bool hitUp = tree.rayCast(p, n, up, 0.0, reach);
        const bool hitDown = tree.rayCast(p, -n, down, 0.0, reach);
        if (!hitUp && !hitDown) return false;
        hit = hitUp && (!hitDown || up.t <= down.t) ? up.point.position : down.point.position;
        return true;
    };
    for (Eigen::Index v = 0; v < region.V.rows(); ++v) {
        const Vec3 p = region.V.row(v).transpose(), n = normals.row(v).transpose();
        const ClosestPoint cp = tree.closestPoint(p);
        // A hit much farther than B's closest point is another sheet of B (the back of a head
        // behind a hole), not the surface over p: 4x allows walls up to ~75° off A's normal.
        const double reach = std::min(limit, 4.0 * cp.distance + 1e-6 * diagonal);
        Vec3 hit;
        bool found = n.squaredNorm() > 0 && castLine(p, n, reach, hit);
        if (!found && n.squaredNorm() > 0) {
            // The line may pass exactly through an edge or a vertex of B, which the ray test
            // (not watertight) can miss: nudge it sideways by a hair and cast again.
            const Vec3 side = n.unitOrthogonal() * (1e-9 * diagonal);
            found = castLine(p + side, n, reach, hit) || castLine(p - side, n, reach, hit);
        }
        if (!found) {
            hit = cp.point.position;
            ++out.fallbacks;
            bool onBoundary = false;
            const Vec3 nb = pseudoNormalAt(b, normalsB, cp.point.triangle, cp.point.barycentric, &onBoundary);
            if (onBoundary && cp.distance > 0 && std::abs((p - hit).dot(nb)) < 0.999 * cp.distance) {
                // B does not reach under p: nothing is known there, so nothing is counted (rather
                // than a sliver fanned out to B's border).
                ++out.uncovered;
                hit = p;
            }
        }
        projected.V.row(v) = hit.transpose();
    }
    out.volume = volumeBetween(region, projected);
    out.area = surfaceArea(region);
    return out;
}

}  // namespace planner::geometry

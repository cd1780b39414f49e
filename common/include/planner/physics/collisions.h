#pragma once
// Collision detection (a hashed voxel grid) and pure collision-constraint kernels.
#include <array>
#include <cmath>
#include <vector>

#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::physics {

// Points hashed into cubic cells of a given size (Teschner et al. 2003's spatial hashing, with a
// counting sort so that a build costs two linear passes and no allocation once warmed up).
class PLANNER_API HashGrid {
public:
    // P #P x 3. cellSize > 0.
    void build(const Vertices& P, double cellSize);
    // Indices of points in the cells overlapping the box [lo, hi]: a superset of those inside, and
    // possibly with repeats (two cells may share a bucket); callers test distance and deduplicate.
    template <class F>
    void forEachInBox(const Vec3& lo, const Vec3& hi, F&& visit) const;
    double cellSize() const { return cell_; }

private:
    size_t hashCell(long long i, long long j, long long k) const;
    double cell_ = 1.0;
    std::vector<int> start_, entries_;
    size_t tableSize_ = 1;
};

// Pairs (i < j) of particles closer than 2 * radius (+ margin), found with `grid` (built on P with
// a cell size >= 2 radius + margin). P #P x 3.
PLANNER_API void findParticlePairs(const Vertices& P, double radius, double margin, const HashGrid& grid,
                                   std::vector<std::array<int, 2>>& pairs);

// Candidate (particle, mesh, triangle) triples whose bounding boxes are within radius + margin.
PLANNER_API void findParticleTriangles(const Vertices& P, double radius, double margin, const HashGrid& grid,
                                       const Vertices& meshX, const Triangles& F, int meshIndex,
                                       std::vector<std::array<int, 3>>& out);

// Two spheres of the same radius: C = |p1 - p2| - 2r >= 0.
PLANNER_API bool projectParticleParticle(const Vec3& p1, const Vec3& p2, double w1, double w2, double minDistance,
                                         Vec3& dp1, Vec3& dp2);

// A sphere (q, radius) against triangle (a, b, c): C = |q - closest| - radius >= 0; the correction
// is shared between the particle and the triangle's vertices by barycentric weight and inverse mass.
PLANNER_API bool projectParticleTriangle(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c, double wq,
                                         const Vec3& wabc, double radius, Vec3& dq, Vec3& da, Vec3& db, Vec3& dc);

// Closest point of triangle (a, b, c) to q; bary (out) its barycentric coordinates.
PLANNER_API Vec3 closestPointOnTriangle(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c, Vec3& bary);

// A sphere against the half-space n.q >= offset.
inline bool projectPlane(const Vec3& q, const Vec3& n, double offset, double radius, Vec3& dq) {
    const double C = n.dot(q) - offset - radius;
    dq = C < 0.0 ? Vec3(-C * n) : Vec3::Zero();
    return C < 0.0;
}

template <class F>
void HashGrid::forEachInBox(const Vec3& lo, const Vec3& hi, F&& visit) const {
    if (entries_.empty()) return;
    const long long i0 = (long long)std::floor(lo.x() / cell_), i1 = (long long)std::floor(hi.x() / cell_);
    const long long j0 = (long long)std::floor(lo.y() / cell_), j1 = (long long)std::floor(hi.y() / cell_);
    const long long k0 = (long long)std::floor(lo.z() / cell_), k1 = (long long)std::floor(hi.z() / cell_);
    if ((i1 - i0 + 1) * (j1 - j0 + 1) * (k1 - k0 + 1) > 4096) {  // a huge box: scan everything once
        for (int e : entries_) visit(e);
        return;
    }
    for (long long i = i0; i <= i1; ++i)
        for (long long j = j0; j <= j1; ++j)
            for (long long k = k0; k <= k1; ++k) {
                const size_t h = hashCell(i, j, k);
                for (int s = start_[h]; s < start_[h + 1]; ++s) visit(entries_[size_t(s)]);
            }
}

}  // namespace planner::physics

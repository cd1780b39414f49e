#include "planner/geometry/hausdorff.h"

#include <algorithm>
#include <stdexcept>

#include "planner/geometry/bvh.h"
#include "planner/geometry/edges.h"

namespace planner::geometry {

namespace {
struct OneSide {
    double max = 0.0, sum = 0.0;
    size_t count = 0;
};

OneSide measure(const TriMesh& from, const TriangleBvh& to) {
    OneSide side;
    auto sample = [&](const Vec3& p) {
        const double d = to.closestPoint(p).distance;
        side.max = std::max(side.max, d);
        side.sum += d;
        ++side.count;
    };
    for (Eigen::Index v = 0; v < from.V.rows(); ++v) sample(from.V.row(v).transpose());
    for (Eigen::Index t = 0; t < from.F.rows(); ++t)
        sample((from.V.row(from.F(t, 0)) + from.V.row(from.F(t, 1)) + from.V.row(from.F(t, 2))).transpose() / 3.0);
    for (const auto& e : uniqueEdges(from)) sample(0.5 * (from.V.row(e[0]) + from.V.row(e[1])).transpose());
    return side;
}
}  // namespace

HausdorffDistance hausdorffDistance(const TriMesh& a, const TriMesh& b) {
    if (a.empty() || b.empty()) throw std::invalid_argument("hausdorffDistance: both meshes need triangles");
    const OneSide ab = measure(a, TriangleBvh(b));
    const OneSide ba = measure(b, TriangleBvh(a));
    HausdorffDistance h;
    h.maxAToB = ab.max;
    h.maxBToA = ba.max;
    h.max = std::max(ab.max, ba.max);
    h.mean = (ab.sum + ba.sum) / static_cast<double>(ab.count + ba.count);
    return h;
}

}  // namespace planner::geometry

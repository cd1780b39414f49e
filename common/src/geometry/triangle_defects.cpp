#include "planner/geometry/triangle_defects.h"

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

namespace planner::geometry {
namespace {

void count(int& n, int& first, Eigen::Index t) {
    if (n++ == 0) first = static_cast<int>(t);
}

}  // namespace

TriangleDefects findTriangleDefects(const Vertices& V, const Triangles& F) {
    TriangleDefects out;
    if (V.rows() == 0) return out;
    const double diagonal2 = (V.colwise().maxCoeff() - V.colwise().minCoeff()).squaredNorm();
    std::vector<std::pair<std::array<int, 3>, int>> sorted;  // sorted corners, triangle
    sorted.reserve(static_cast<std::size_t>(F.rows()));
    for (Eigen::Index t = 0; t < F.rows(); ++t) {
        const int a = F(t, 0), b = F(t, 1), c = F(t, 2);
        if (a == b || b == c || a == c) {
            count(out.repeatedCorner, out.firstRepeatedCorner, t);
        } else {
            const Vec3 pa = V.row(a), pb = V.row(b), pc = V.row(c);
            if ((pb - pa).cross(pc - pa).norm() <= 1e-12 * diagonal2) count(out.zeroArea, out.firstZeroArea, t);
        }
        std::array<int, 3> corners{a, b, c};
        std::sort(corners.begin(), corners.end());
        sorted.emplace_back(corners, static_cast<int>(t));
    }
    // Equal corners end up side by side, the earliest triangle first.
    std::sort(sorted.begin(), sorted.end());
    std::size_t runStart = 0;
    for (std::size_t i = 1; i < sorted.size(); ++i) {
        if (sorted[i].first != sorted[runStart].first) {
            runStart = i;
            continue;
        }
        ++out.duplicate;
        if (out.firstDuplicate < 0 || sorted[i].second < out.firstDuplicate) {
            out.firstDuplicate = sorted[i].second;
            out.duplicateOf = sorted[runStart].second;
        }
    }
    return out;
}

}  // namespace planner::geometry

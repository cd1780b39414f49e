#include "planner/geometry/primitives.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "planner/geometry/subdivide_midpoint.h"

namespace planner::geometry {

TriMesh icosphere(int level, double radius) {
    if (level < 0 || level > 8) throw std::invalid_argument("icosphere: level must be 0..8");
    if (!(radius > 0.0)) throw std::invalid_argument("icosphere: the radius must be positive");
    const double p = (1.0 + std::sqrt(5.0)) / 2.0;
    TriMesh m;
    m.V.resize(12, 3);
    m.V << -1, p, 0, 1, p, 0, -1, -p, 0, 1, -p, 0, 0, -1, p, 0, 1, p, 0, -1, -p, 0, 1, -p, p, 0, -1, p, 0, 1, -p, 0,
        -1, -p, 0, 1;
    m.F.resize(20, 3);
    m.F << 0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3, 9, 4,
        3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1;
    for (int l = 0; l <= level; ++l) {
        if (l > 0) m = subdivideMidpoint(m);
        m.V.rowwise().normalize();
    }
    m.V *= radius;
    return m;
}

TriMesh flatDisc(double radius, int rings) {
    if (rings < 1) throw std::invalid_argument("flatDisc: at least one ring");
    if (!(radius > 0.0)) throw std::invalid_argument("flatDisc: the radius must be positive");
    const double pi = std::acos(-1.0);
    std::vector<int> first(static_cast<size_t>(rings) + 1);
    int count = 1;
    for (int k = 1; k <= rings; ++k) {
        first[static_cast<size_t>(k)] = count;
        count += 6 * k;
    }
    TriMesh m;
    m.V.resize(count, 3);
    m.V.row(0).setZero();
    for (int k = 1; k <= rings; ++k) {
        const double r = radius * k / rings;
        for (int j = 0; j < 6 * k; ++j) {
            const double a = 2.0 * pi * j / (6 * k);
            m.V.row(first[static_cast<size_t>(k)] + j) << r * std::cos(a), r * std::sin(a), 0.0;
        }
    }
    std::vector<std::array<int, 3>> tris;
    for (int j = 0; j < 6; ++j) tris.push_back({0, 1 + j, 1 + (j + 1) % 6});
    // Zip ring k-1 to ring k, always advancing the ring whose next vertex comes first by angle.
    for (int k = 2; k <= rings; ++k) {
        const int n1 = 6 * (k - 1), n2 = 6 * k;
        const int f1 = first[static_cast<size_t>(k - 1)], f2 = first[static_cast<size_t>(k)];
        int i = 0, j = 0;
        while (i < n1 || j < n2) {
            const double nextInner = static_cast<double>(i + 1) / n1, nextOuter = static_cast<double>(j + 1) / n2;
            if (j >= n2 || (i < n1 && nextInner < nextOuter)) {
                tris.push_back({f1 + i % n1, f2 + j % n2, f1 + (i + 1) % n1});
                ++i;
            } else {
                tris.push_back({f1 + i % n1, f2 + j % n2, f2 + (j + 1) % n2});
                ++j;
            }
        }
    }
    m.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
    for (size_t t = 0; t < tris.size(); ++t) m.F.row(static_cast<Eigen::Index>(t)) << tris[t][0], tris[t][1], tris[t][2];
    return m;
}

}  // namespace planner::geometry

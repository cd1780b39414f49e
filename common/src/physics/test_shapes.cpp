#include "planner/physics/test_shapes.h"

#include <cmath>
#include <map>

#include "planner/geometry/primitives.h"
#include "planner/physics/vertex_areas.h"
#include "planner/physics/volume.h"

namespace planner::physics {

TriMesh makeIcosphere(int subdivisions, double radius, const Vec3& centre) {
    TriMesh m = geometry::icosphere(subdivisions, radius);
    m.V.rowwise() += centre.transpose();
    return m;
}

TriMesh makeFanClosedDisc(double radius, int rings, std::vector<int>& fixed) {
    // Ring r has 6 r vertices on a hexagon-like polygon projected to the circle of radius r/rings.
    std::vector<Vec3> v = {Vec3::Zero()};
    std::vector<int> ringStart = {0};
    for (int r = 1; r <= rings; ++r) {
        ringStart.push_back(int(v.size()));
        for (int k = 0; k < 6 * r; ++k) {
            const double a = 2.0 * M_PI * k / (6.0 * r);
            v.emplace_back(radius * r / rings * std::cos(a), radius * r / rings * std::sin(a), 0.0);
        }
    }
    std::vector<std::array<int, 3>> f;
    // Stitch ring r-1 (n0 = 6(r-1) vertices, 1 for r = 1) to ring r (n1 = 6r) by advancing along
    // the one whose next vertex has the smaller angle: counter-clockwise seen from +z.
    for (int r = 1; r <= rings; ++r) {
        const int n0 = r == 1 ? 1 : 6 * (r - 1), n1 = 6 * r, s0 = ringStart[size_t(r - 1)], s1 = ringStart[size_t(r)];
        int i = n0 == 1 ? 1 : 0, j = 0;  // the centre (r = 1) is never advanced past
        while (i < n0 || j < n1) {
            const double ai = n0 == 1 ? 1e9 : double(i + 1) / n0, aj = double(j + 1) / n1;
            if (j < n1 && (aj <= ai || i >= n0 || n0 == 1)) {
                f.push_back({s0 + i % n0, s1 + j % n1, s1 + (j + 1) % n1});
                ++j;
            } else {
                f.push_back({s0 + i % n0, s1 + j % n1, s0 + (i + 1) % n0});
                ++i;
            }
        }
    }
    // The fan: centre below the boundary's centroid (same plane), triangles facing -z.
    const int centre = int(v.size());
    Vec3 c = Vec3::Zero();
    const int sb = ringStart.back(), nb = 6 * rings;
    for (int k = 0; k < nb; ++k) c += v[size_t(sb + k)];
    v.push_back(c / nb);
    for (int k = 0; k < nb; ++k) f.push_back({centre, sb + (k + 1) % nb, sb + k});
    fixed.clear();
    for (int k = 0; k < nb; ++k) fixed.push_back(sb + k);
    fixed.push_back(centre);
    TriMesh m;
    m.V.resize(Eigen::Index(v.size()), 3);
    for (size_t i = 0; i < v.size(); ++i) m.V.row(Eigen::Index(i)) = v[i].transpose();
    m.F.resize(Eigen::Index(f.size()), 3);
    for (size_t i = 0; i < f.size(); ++i) m.F.row(Eigen::Index(i)) << f[i][0], f[i][1], f[i][2];
    return m;
}

TriMesh makeClothGrid(int n, double side, double height, double cx, double cz) {
    TriMesh m;
    m.V.resize(n * n, 3);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            m.V.row(i * n + j) << cx - side / 2 + side * j / (n - 1), height, cz - side / 2 + side * i / (n - 1);
    m.F.resize(2 * (n - 1) * (n - 1), 3);
    int t = 0;
    for (int i = 0; i + 1 < n; ++i)
        for (int j = 0; j + 1 < n; ++j) {
            const int a = i * n + j, b = a + 1, c = a + n, d = c + 1;
            m.F.row(t++) << a, c, b;  // normal +y
            m.F.row(t++) << b, c, d;
        }
    return m;
}

InjectionProblem makeDiscProblem(const DiscProblemOptions& o) {
    InjectionProblem p;
    p.closed = makeFanClosedDisc(o.radius, o.rings, p.fixed);
    // Tissue mass on the patch only: the fan is a virtual closing surface.
    Triangles patch = p.closed.F.topRows(p.closed.F.rows() - 6 * o.rings);
    p.masses = massesByArea(p.closed.V, patch, o.tissueMass);
    p.stiffness = o.stiffness;
    p.gravity = o.gravity;
    p.density = o.density;
    p.targetVolume = closedVolume(p.closed.V, p.closed.F) + o.injectedVolume;
    return p;
}

InjectionProblem makeBalloonProblem(int subdivisions, double radius, double injectedVolume, double stiffness,
                                    double mass) {
    InjectionProblem p;
    p.closed = makeIcosphere(subdivisions, radius);
    for (Eigen::Index i = 0; i < p.closed.V.rows(); ++i)
        if (p.closed.V(i, 1) < -0.7 * radius) p.fixed.push_back(int(i));
    p.masses = massesByArea(p.closed.V, p.closed.F, mass);
    p.stiffness = stiffness;
    p.targetVolume = closedVolume(p.closed.V, p.closed.F) + injectedVolume;
    return p;
}

}  // namespace planner::physics

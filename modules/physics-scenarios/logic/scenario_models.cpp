#include "scenario_models.h"

namespace planner::scenarios {

TriMesh toDecimetres(const TriMesh& metres) { return TriMesh{metres.V * 10.0, metres.F}; }

TriMesh particlesAsMesh(const Vertices& particles, double radius) {
    static const double corners[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    static const int faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    TriMesh mesh;
    mesh.V.resize(particles.rows() * 6, 3);
    mesh.F.resize(particles.rows() * 8, 3);
    for (Eigen::Index p = 0; p < particles.rows(); ++p) {
        for (int c = 0; c < 6; ++c)
            for (int k = 0; k < 3; ++k) mesh.V(p * 6 + c, k) = (particles(p, k) + radius * corners[c][k]) * 10.0;
        for (int f = 0; f < 8; ++f)
            for (int k = 0; k < 3; ++k) mesh.F(p * 8 + f, k) = static_cast<int>(p * 6) + faces[f][k];
    }
    return mesh;
}

}  // namespace planner::scenarios

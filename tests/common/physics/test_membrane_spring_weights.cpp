// membraneSpringWeights (Van Gelder's springs): the property that defines them, against the
// continuum: under an equibiaxial stretch by e a linear isotropic membrane (2D modulus 2k / sqrt 3,
// Poisson's ratio 1/3, the equilateral spring network's) stores sqrt(3) k e^2 per unit area,
// whatever the triangles, and the weighted springs store exactly that (uniform ones do not).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/geometry/edges.h"
#include "planner/physics/membrane_spring_weights.h"

using namespace planner;
using namespace planner::physics;

namespace {

// A unit square cut into an n x n grid of squares, each split along one diagonal; `jitter`
// moves the interior vertices (seeded), which gives another triangulation of the same square.
TriMesh square(int n, double jitter, unsigned seed) {
    TriMesh m;
    m.V.resize((n + 1) * (n + 1), 3);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const bool inside = i > 0 && j > 0 && i < n && j < n;
            m.V.row(j * (n + 1) + i) << (i + (inside ? u(rng) : 0.0)) / n, (j + (inside ? u(rng) : 0.0)) / n, 0.0;
        }
    m.F.resize(2 * n * n, 3);
    int t = 0;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
            m.F.row(t++) << a, b, c;
            m.F.row(t++) << a, c, d;
        }
    return m;
}

// sum_e k w_e / 2 (l_e - L_e)^2 with every length stretched by (1 + e).
double stretchedEnergy(const TriMesh& m, const Eigen::VectorXd& w, double k, double e) {
    const auto edges = geometry::uniqueEdges(m.F);
    double energy = 0;
    for (size_t s = 0; s < edges.size(); ++s) {
        const double L = (m.V.row(edges[s][0]) - m.V.row(edges[s][1])).norm();
        energy += 0.5 * k * w(static_cast<Eigen::Index>(s)) * (e * L) * (e * L);
    }
    return energy;
}

}  // namespace

TEST(MembraneSpringWeights, EquilateralTrianglesWeighOne) {
    Vertices V(4, 3);
    V << 0, 0, 0, 1, 0, 0, 0.5, std::sqrt(3.0) / 2, 0, 1.5, std::sqrt(3.0) / 2, 0;
    Triangles F(2, 3);
    F << 0, 1, 2, 1, 3, 2;
    const auto edges = geometry::uniqueEdges(F);
    const Eigen::VectorXd w = membraneSpringWeights(V, F, edges);
    ASSERT_EQ(w.size(), 5);
    for (size_t e = 0; e < edges.size(); ++e) {
        const bool shared = (edges[e][0] == 1 && edges[e][1] == 2) || (edges[e][0] == 2 && edges[e][1] == 1);
        // A border edge has one triangle (half the weight of the uniform network's interior edge).
        EXPECT_NEAR(w(static_cast<Eigen::Index>(e)), shared ? 1.0 : 0.5, 1e-12);
    }
    // Scale-free: the same triangles in millimetres weigh the same.
    EXPECT_LT((membraneSpringWeights(V * 1e-3, F, edges) - w).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(MembraneSpringWeights, AnEquibiaxialStretchStoresTheContinuumEnergyOnAnyTriangulation) {
    const double k = 50.0, e = 0.01;
    const double continuum = std::sqrt(3.0) * k * e * e * 1.0;  // per unit area, the square's area 1
    double uniformMin = 1e300, uniformMax = 0;
    for (const auto& [n, jitter, seed] : {std::tuple{8, 0.0, 1u}, std::tuple{8, 0.35, 2u}, std::tuple{13, 0.3, 3u}}) {
        const TriMesh m = square(n, jitter, seed);
        const auto edges = geometry::uniqueEdges(m.F);
        const Eigen::VectorXd w = membraneSpringWeights(m.V, m.F, edges);
        EXPECT_NEAR(stretchedEnergy(m, w, k, e), continuum, 1e-12 * continuum) << n << " " << jitter;
        const double uniform = stretchedEnergy(m, Eigen::VectorXd::Ones(w.size()), k, e);
        uniformMin = std::min(uniformMin, uniform);
        uniformMax = std::max(uniformMax, uniform);
    }
    // Uniform springs store different energies on the three triangulations (why the weights
    // exist): 7.6 % apart here.
    EXPECT_GT(uniformMax / uniformMin, 1.05);
}

TEST(MembraneSpringWeights, AnEdgeOutsideTheTrianglesIsASpringOfItsOwn) {
    Vertices V(4, 3);
    V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5;
    Triangles F(1, 3);
    F << 0, 1, 2;
    const std::vector<std::array<int, 2>> edges = {{0, 1}, {2, 3}, {3, 3}};
    const Eigen::VectorXd w = membraneSpringWeights(V, F, edges);
    EXPECT_NEAR(w(0), 2.0 / std::sqrt(3.0) * 0.5, 1e-12);
    EXPECT_EQ(w(1), 1.0);
    EXPECT_EQ(w(2), 1.0);  // zero length
    EXPECT_THROW(membraneSpringWeights(V, F, {{0, 4}}), std::invalid_argument);
    // A sliver: its short edge's weight is clamped, not 1e9.
    Vertices S(4, 3);
    S << 0, 0, 0, 1e-6, 0, 0, 0.5, 1, 0, 0.5, -1, 0;
    Triangles T(2, 3);
    T << 0, 1, 2, 1, 0, 3;
    EXPECT_EQ(membraneSpringWeights(S, T, {{0, 1}})(0), 1e2);
}

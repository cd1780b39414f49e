// The tissue terms of the injection energy: the hydrostatic potential, quadratic bending and the
// deep layer; each against finite differences and an analytic value, and in the equilibrium solve.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "planner/physics/bending.h"
#include "planner/physics/bending_constraint.h"
#include "planner/physics/hydrostatic.h"
#include "planner/physics/injection.h"
#include "planner/physics/test_shapes.h"
#include "planner/physics/volume.h"

using namespace planner;
using namespace planner::physics;

namespace {

// A deterministic, smooth perturbation of every vertex (amplitude a).
Vertices wobble(const Vertices& V, double a) {
    Vertices x = V;
    for (Eigen::Index i = 0; i < V.rows(); ++i)
        for (int c = 0; c < 3; ++c) x(i, c) += a * std::sin(1.7 * double(i) + 2.3 * c);
    return x;
}

Triangles patchOf(const InjectionProblem& p, int rings) { return p.closed.F.topRows(p.closed.F.rows() - 6 * rings); }

}  // namespace

TEST(HydrostaticPotential, GradientAndHessianMatchFiniteDifferences) {
    const TriMesh m = makeIcosphere(1, 0.02);
    const Vertices x = wobble(m.V, 1e-3);
    const Vec3 g(0.3, -9.7, 1.1), o(0.001, 0.002, -0.003);
    const double rho = 900.0;
    Vertices grad = Vertices::Zero(x.rows(), 3);
    hydrostaticPotential(x, m.F, rho, g, o, &grad);
    const double h = 1e-7;
    double worst = 0.0, scale = grad.cwiseAbs().maxCoeff();
    for (Eigen::Index i = 0; i < x.rows(); i += 3)
        for (int c = 0; c < 3; ++c) {
            Vertices xp = x, xm = x;
            xp(i, c) += h, xm(i, c) -= h;
            const double fd = (hydrostaticPotential(xp, m.F, rho, g, o, nullptr) - hydrostaticPotential(xm, m.F, rho, g, o, nullptr)) / (2 * h);
            worst = std::max(worst, std::abs(fd - grad(i, c)));
        }
    EXPECT_LE(worst, 1e-6 * scale);
    // Hessian blocks of a few triangles against differences of the gradient.
    std::array<Eigen::Matrix3d, 9> H;
    for (Eigen::Index t : {0, 7, 33}) {
        Triangles one = m.F.row(t);
        hydrostaticPotentialTriangleHessian(x, m.F, t, rho, g, o, H);
        for (int j = 0; j < 3; ++j)
            for (int c = 0; c < 3; ++c) {
                Vertices xp = x, xm = x, gp = Vertices::Zero(x.rows(), 3), gm = gp;
                xp(one(0, j), c) += h, xm(one(0, j), c) -= h;
                hydrostaticPotential(xp, one, rho, g, o, &gp);
                hydrostaticPotential(xm, one, rho, g, o, &gm);
                for (int i = 0; i < 3; ++i) {
                    const Vec3 fd = (gp.row(one(0, i)) - gm.row(one(0, i))).transpose() / (2 * h);
                    const Vec3 an = H[size_t(3 * i + j)].col(c);
                    EXPECT_LE((fd - an).norm(), 1e-6 * (an.norm() + rho * 9.7 * 1e-4)) << t << " " << i << " " << j;
                }
            }
    }
}

TEST(HydrostaticPotential, TotalForceIsTheFluidsWeightAndEnergyIsItsPotential) {
    const TriMesh m = makeIcosphere(2, 0.02, Vec3(0.01, 0.05, 0.0));
    const Vertices x = wobble(m.V, 2e-3);  // any closed shape
    const Vec3 g(0, -9.81, 0);
    const double rho = 1000.0;
    Vertices grad = Vertices::Zero(x.rows(), 3);
    const double E = hydrostaticPotential(x, m.F, rho, g, Vec3::Zero(), &grad);
    const double V = closedVolume(x, m.F);
    const Vec3 force = -grad.colwise().sum().transpose();
    EXPECT_LE((force - rho * V * g).norm(), 1e-9 * rho * V * 9.81);
    // E = rho g V * (height of the centroid): a translation by dy changes it by rho g V dy.
    Vertices up = x;
    up.col(1).array() += 0.01;
    EXPECT_NEAR(hydrostaticPotential(up, m.F, rho, g, Vec3::Zero(), nullptr) - E, rho * 9.81 * V * 0.01, 1e-9 * rho * 9.81 * V * 0.01);
}

TEST(Bending, ZeroForRigidAndLinearMotionOfAFlatPatchAndThePlateEnergyForAQuadratic) {
    DiscProblemOptions d;
    d.rings = 28;
    const InjectionProblem p = makeDiscProblem(d);
    const Triangles patch = patchOf(p, d.rings);
    const auto hinges = bendingHinges(p.closed.V, patch);
    ASSERT_FALSE(hinges.empty());
    const Vertices& X = p.closed.V;
    Vertices lin = X;
    for (Eigen::Index i = 0; i < X.rows(); ++i) lin.row(i) += Eigen::RowVector3d(0.1 * X(i, 0) + 0.2 * X(i, 1) + 1e-3, 0.05 * X(i, 1), 0.3 * X(i, 0) - 0.2 * X(i, 1));
    EXPECT_LE(bendingEnergy(hinges, X, lin, 1.0, nullptr), 1e-12);
    // A clamped bump w = a (1 - r^2/R^2)^2 (w = w' = 0 on the rim, so the Gaussian-curvature part
    // of the edge-based energy integrates to zero): D/2 int (Laplace w)^2 = D/2 a^2 64 pi / (3 R^2).
    const double D = 2e-4, a = 1e-3, R = d.radius;
    Vertices bump = X;
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
        const double s = 1.0 - (X(i, 0) * X(i, 0) + X(i, 1) * X(i, 1)) / (R * R);
        bump(i, 2) += a * s * s;
    }
    const double plate = 0.5 * D * a * a * 64.0 * M_PI / (3.0 * R * R);
    // the rim's missing half-hinges cost ~3.2 / rings (measured 0.885 at 28 rings, 0.906 at 40)
    EXPECT_NEAR(bendingEnergy(hinges, X, bump, D, nullptr) / plate, 1.0 - 3.2 / d.rings, 0.03);
    // gradient against finite differences
    const Vertices x = wobble(X, 1e-3);
    Vertices grad = Vertices::Zero(X.rows(), 3);
    bendingEnergy(hinges, X, x, D, &grad);
    const double h = 1e-7;
    for (Eigen::Index i = 0; i < X.rows(); i += 17)
        for (int c = 0; c < 3; ++c) {
            Vertices xp = x, xm = x;
            xp(i, c) += h, xm(i, c) -= h;
            const double fd = (bendingEnergy(hinges, X, xp, D, nullptr) - bendingEnergy(hinges, X, xm, D, nullptr)) / (2 * h);
            EXPECT_NEAR(fd, grad(i, c), 1e-6 * grad.cwiseAbs().maxCoeff());
        }
}

namespace {

// The disc with gravity along -z (into the patch), a potential load, bending over the patch plus
// an outside ring of unreferenced fixed vertices (the clamped rim), and a deep layer.
InjectionProblem tissueDisc(double dV) {
    DiscProblemOptions d;
    d.rings = 10;
    d.injectedVolume = dV;
    d.density = 900.0;
    d.gravity = Vec3(0, 0, -9.81);
    InjectionProblem p = makeDiscProblem(d);
    const Triangles patch = patchOf(p, d.rings);
    // One ring of extra vertices outside the rim, fixed, in no triangle of closed.F: the bending
    // triangles join each rim edge to one of them.
    const Eigen::Index n0 = p.closed.V.rows();
    std::vector<std::array<int, 3>> extra;
    std::vector<Vec3> outside;
    for (Eigen::Index t = 0; t < patch.rows(); ++t)
        for (int c = 0; c < 3; ++c) {
            const int a = patch(t, c), b = patch(t, (c + 1) % 3);
            const bool rimA = std::find(p.fixed.begin(), p.fixed.end(), a) != p.fixed.end();
            const bool rimB = std::find(p.fixed.begin(), p.fixed.end(), b) != p.fixed.end();
            if (!rimA || !rimB) continue;
            const Vec3 m = 0.5 * (p.closed.V.row(a) + p.closed.V.row(b)).transpose();
            outside.push_back(m * 1.08);  // beyond the rim, in the plane
            extra.push_back({b, a, int(n0 + Eigen::Index(outside.size()) - 1)});
        }
    p.closed.V.conservativeResize(n0 + Eigen::Index(outside.size()), 3);
    p.masses.conservativeResize(p.closed.V.rows());
    for (size_t k = 0; k < outside.size(); ++k) {
        p.closed.V.row(n0 + Eigen::Index(k)) = outside[k].transpose();
        p.masses(n0 + Eigen::Index(k)) = 0.0;
        p.fixed.push_back(int(n0 + Eigen::Index(k)));
    }
    p.bendingTriangles.resize(patch.rows() + Eigen::Index(extra.size()), 3);
    p.bendingTriangles.topRows(patch.rows()) = patch;
    for (size_t k = 0; k < extra.size(); ++k)
        p.bendingTriangles.row(patch.rows() + Eigen::Index(k)) << extra[k][0], extra[k][1], extra[k][2];
    p.bendingStiffness = 2e-4;
    p.hydrostaticModel = HydrostaticModel::Potential;
    p.deepLayerNormals = Vertices::Zero(p.closed.V.rows(), 3);
    for (Eigen::Index i = 0; i < n0 - 1; ++i) p.deepLayerNormals(i, 2) = 1.0;  // the patch faces +z
    return p;
}

}  // namespace

TEST(TissueEquilibrium, PotentialLoadBendingAndDeepLayerConvergeQuadratically) {
    const InjectionProblem p = tissueDisc(1e-6);
    const SolveResult r = solveInjection(p, SolverKind::Equilibrium, {});
    ASSERT_EQ(r.status, SolveStatus::Converged) << r.message;
    EXPECT_LE(r.iterations, 15);
    EXPECT_LE(r.residual, 1e-8);
    EXPECT_NEAR(r.volume, p.targetVolume, 1e-6 * 1e-6);
    // the outside ring did not move; nothing went in by more than 0.1 mm
    for (int f : p.fixed) EXPECT_EQ((r.x.row(f) - p.closed.V.row(f)).norm(), 0.0);
    double inward = 0.0;
    for (Eigen::Index i = 0; i < p.closed.V.rows(); ++i) inward = std::max(inward, -(r.x(i, 2) - p.closed.V(i, 2)));
    EXPECT_LE(inward, 1e-4);
    // the energy decreases monotonically
    for (size_t k = 1; k < r.energyHistory.size(); ++k) EXPECT_LE(r.energyHistory[k], r.energyHistory[k - 1] + 1e-12);
}

TEST(TissueEquilibrium, PbdAcceptsUnreferencedFixedVerticesAndSolvesTheThesisModel) {
    const InjectionProblem p = tissueDisc(0.5e-6);
    SolveOptions o;
    o.maxIterations = 300;  // not to convergence: the point is that the input is accepted
    for (SolverKind k : {SolverKind::PbdThesis, SolverKind::Xpbd}) {
        const SolveResult r = solveInjection(p, k, o);
        EXPECT_NE(r.status, SolveStatus::InvalidInput) << r.message;
        EXPECT_TRUE(r.x.allFinite());
        EXPECT_NEAR(r.volume, p.targetVolume, 1e-3 * 0.5e-6);
    }
}

TEST(TissueEquilibrium, AnUnreferencedVertexMustBeFixed) {
    InjectionProblem p = tissueDisc(1e-6);
    p.fixed.pop_back();  // the last outside vertex is now free, and nothing holds it
    EXPECT_EQ(solveInjection(p, SolverKind::Equilibrium, {}).status, SolveStatus::InvalidInput);
}

// A scan's sliver next to a hinge must not make that hinge ~1e14 times stiffer than its
// neighbours (it stalled Newton on an open scan): cotangents are limited to cot(1°), the
// weight's area floored at two 1° triangles on the hinge edge.
TEST(Bending, ASliverGivesABoundedHinge) {
    Vertices X(4, 3);
    X << 0, 0, 0,  //
        1, 0, 0,   //
        0.5, 0.5, 0,  // a good triangle above the edge 0-1
        0.5, -1e-8, 0;  // a sliver below it (angles ~2e-6 degrees at 0 and 1)
    Triangles F(2, 3);
    F << 0, 1, 2,  //
        1, 0, 3;
    const auto hinges = bendingHinges(X, F);
    ASSERT_EQ(hinges.size(), 1u);
    const double cot1 = 1.0 / std::tan(M_PI / 180.0);
    for (double k : hinges[0].k) EXPECT_LE(std::abs(k), 2 * cot1 + 1e-9);
    EXPECT_LE(hinges[0].weight, cot1 + 1e-9);  // |e0| = 1
    EXPECT_GT(hinges[0].weight, 0.0);
}

// The hinge as a constraint: its energy 1/(2 alpha) |C|^2 is the hinge's bending energy with
// D = 1/alpha, and one projection meets the (linear) constraint: hard XPBD and PBD with s = 1.
TEST(BendingConstraint, EnergyIsTheHingesAndOneProjectionMeetsIt) {
    DiscProblemOptions d;
    d.rings = 6;
    const InjectionProblem p = makeDiscProblem(d);
    const Vertices& X = p.closed.V;
    const auto hinges = bendingHinges(X, patchOf(p, d.rings));
    ASSERT_FALSE(hinges.empty());
    const Vertices x = wobble(X, 2e-4);
    const double D = 3e-4;
    int checked = 0;
    for (size_t e = 0; e < hinges.size(); e += 7, ++checked) {
        const BendingHinge& h = hinges[e];
        std::array<Vec3, 4> xs, Xs, dp;
        const std::array<double, 4> w = {1.0, 2.0, 0.5, 1.5};
        for (size_t j = 0; j < 4; ++j) xs[j] = x.row(h.v[j]).transpose(), Xs[j] = X.row(h.v[j]).transpose();
        Vec3 C = Vec3::Zero();
        for (size_t j = 0; j < 4; ++j) C += std::sqrt(h.weight) * h.k[j] * (xs[j] - Xs[j]);
        EXPECT_NEAR(0.5 * D * C.squaredNorm(), bendingEnergy({h}, X, x, D, nullptr), 1e-12 * (1 + C.squaredNorm() * D));
        Vec3 dl;
        ASSERT_TRUE(projectBendingXpbd(h, xs, Xs, w, 0.0, Vec3::Zero(), dp, dl));
        std::array<Vec3, 4> moved = xs;
        for (size_t j = 0; j < 4; ++j) moved[j] += dp[j];
        EXPECT_NEAR(bendingEnergy({h}, X, [&] {
                        Vertices y = x;
                        for (size_t j = 0; j < 4; ++j) y.row(h.v[j]) = moved[j].transpose();
                        return y;
                    }(), D, nullptr), 0.0, 1e-12 * bendingEnergy({h}, X, x, D, nullptr) + 1e-30);
        std::array<Vec3, 4> dpPbd;
        ASSERT_TRUE(projectBendingPbd(h, xs, Xs, w, 1.0, dpPbd));
        for (size_t j = 0; j < 4; ++j) EXPECT_LT((dpPbd[j] - dp[j]).norm(), 1e-12 * (1 + dp[j].norm()));
        // a fixed vertex (w = 0) is not moved
        const std::array<double, 4> pinned = {0.0, 1.0, 1.0, 1.0};
        ASSERT_TRUE(projectBendingXpbd(h, xs, Xs, pinned, 0.0, Vec3::Zero(), dp, dl));
        EXPECT_EQ(dp[0].norm(), 0.0);
    }
    EXPECT_GT(checked, 5);
}

// XPBD with the hinges as constraints reaches the equilibrium solver's shape for the same energy
// (springs, gravity, bending, the volume; no hydrostatic load, no deep layer, which XPBD lacks).
TEST(BendingConstraint, XpbdWithBendingAgreesWithEquilibrium) {
    InjectionProblem p = tissueDisc(1e-6);
    p.density = 0.0;
    p.deepLayerNormals.resize(0, 3);
    const SolveResult eq = solveInjection(p, SolverKind::Equilibrium, {});
    ASSERT_EQ(eq.status, SolveStatus::Converged) << eq.message;
    SolveOptions o;
    // XPBD's fixed point is biased by O(dt^2): measured on the exact energy its residual levels
    // off near 8e-4 (the shape then within 1e-4 of the equilibrium's, after ~15000 steps); the
    // stop at 1e-3 comes after ~100 steps, within 0.5 % of it.
    o.timeStep = 2e-4;
    o.tolerance = 1e-3;
    o.maxIterations = 200000;
    const SolveResult xp = solveInjection(p, SolverKind::Xpbd, o);
    EXPECT_EQ(xp.status, SolveStatus::Converged) << xp.message << " residual " << xp.residual;
    double peak = 0.0;
    for (Eigen::Index i = 0; i < p.closed.V.rows(); ++i) peak = std::max(peak, (eq.x.row(i) - p.closed.V.row(i)).norm());
    const double rms = std::sqrt((xp.x - eq.x).rowwise().squaredNorm().mean());
    EXPECT_LT(rms, 1e-2 * peak) << "rms " << rms << " of " << peak;
    // and the bending mattered: without it the equilibrium is another shape
    InjectionProblem slack = p;
    slack.bendingStiffness = 0.0;
    const SolveResult membrane = solveInjection(slack, SolverKind::Equilibrium, {});
    ASSERT_EQ(membrane.status, SolveStatus::Converged);
    EXPECT_GT(std::sqrt((membrane.x - eq.x).rowwise().squaredNorm().mean()), 10.0 * rms);
    std::cout << "xpbd with bending: " << xp.iterations << " steps, rms " << rms << " m of " << peak << " m\n";
}

// The equilibrium solver's two factorisations (CHOLMOD supernodal LL^T when the build has it,
// Eigen's SimplicialLDLT otherwise or on request) reach the same equilibrium, and the supernodal
// one (dense BLAS kernels, OpenMP regions inside CHOLMOD) is bitwise repeatable.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "planner/physics/injection.h"
#include "planner/physics/test_shapes.h"

using namespace planner;
using namespace planner::physics;

namespace {

SolveResult solve(const InjectionProblem& p, bool supernodal, int threads = 1) {
    SolveOptions o;
    o.tolerance = 1e-12;
    o.supernodal = supernodal;
    o.threads = threads;
    return solveInjection(p, SolverKind::Equilibrium, o);
}

void expectSameEquilibrium(const InjectionProblem& p) {
    const SolveResult a = solve(p, true), b = solve(p, false);
    ASSERT_EQ(a.status, SolveStatus::Converged) << a.message;
    ASSERT_EQ(b.status, SolveStatus::Converged) << b.message;
    const double maxDisp = (b.x - p.closed.V).rowwise().norm().maxCoeff();
    ASSERT_GT(maxDisp, 0.0);
    const double diff = (a.x - b.x).rowwise().norm().maxCoeff();
    EXPECT_LE(diff, 1e-9 * maxDisp) << "max difference " << diff << " m of a max displacement " << maxDisp << " m";
    EXPECT_NEAR(a.pressure, b.pressure, 1e-9 * std::abs(b.pressure));
    std::cout << "supernodal vs simplicial: max difference " << diff / maxDisp << " of the max displacement\n";
}

}  // namespace

TEST(EquilibriumFactorisation, SupernodalAndSimplicialAgreeOnTheDisc) {
    DiscProblemOptions d;
    d.rings = 20;  // ~1300 vertices: supernodes large enough for the dense kernels
    d.injectedVolume = 2e-6;
    expectSameEquilibrium(makeDiscProblem(d));
}

TEST(EquilibriumFactorisation, SupernodalAndSimplicialAgreeOnTheHydrostaticBalloon) {
    InjectionProblem p = makeBalloonProblem(3, 0.02, 3e-6, 50.0, 0.02);
    p.density = 1000.0;
    expectSameEquilibrium(p);
}

TEST(EquilibriumFactorisation, SupernodalIsBitwiseRepeatableAcrossThreadCounts) {
    DiscProblemOptions d;
    d.rings = 20;
    const InjectionProblem p = makeDiscProblem(d);
    const SolveResult one = solve(p, true, 1), two = solve(p, true, 2), again = solve(p, true, 1);
    ASSERT_EQ(one.status, SolveStatus::Converged) << one.message;
    EXPECT_TRUE(one.x == two.x);
    EXPECT_TRUE(one.x == again.x);
    EXPECT_EQ(one.iterations, two.iterations);
}

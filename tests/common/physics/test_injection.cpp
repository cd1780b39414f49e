// The fat-grafting solvers on the disc and balloon fixtures.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "planner/physics/injection.h"
#include "planner/physics/membrane_spring_weights.h"
#include "planner/physics/mesh_edges.h"
#include "planner/physics/test_shapes.h"
#include "planner/physics/volume.h"

using namespace planner;
using namespace planner::physics;

namespace {

SolveResult solveDisc(SolverKind kind, int rings, const SolveOptions& o = {}) {
    DiscProblemOptions d;
    d.rings = rings;
    return solveInjection(makeDiscProblem(d), kind, o);
}

double maxDisplacement(const InjectionProblem& p, const Vertices& x) {
    return (x - p.closed.V).rowwise().norm().maxCoeff();
}

}  // namespace

TEST(Equilibrium, InflatesTheDiscToTheTargetVolume) {
    DiscProblemOptions d;
    d.rings = 13;
    const InjectionProblem p = makeDiscProblem(d);
    const SolveResult r = solveInjection(p, SolverKind::Equilibrium, {});
    ASSERT_EQ(r.status, SolveStatus::Converged) << r.message;
    EXPECT_LE(std::abs(r.volume - p.targetVolume), 1e-6 * 2e-6);
    EXPECT_NEAR(closedVolume(r.x, p.closed.F), p.targetVolume, 1e-12);
    EXPECT_LE(r.residual, 1e-8);
    EXPECT_GT(r.pressure, 0.0);  // inflated: the fluid pushes outwards
    EXPECT_GT(maxDisplacement(p, r.x), 1e-3);  // a dome of a few mm
    EXPECT_TRUE(r.x.allFinite());
    std::cout << "iterations " << r.iterations << " pressure " << r.pressure << " Pa, max disp "
              << maxDisplacement(p, r.x) << " m, strain " << r.maxStrain << "\n";
}

TEST(Equilibrium, EnergyDecreasesMonotonically) {
    DiscProblemOptions d;
    d.rings = 10;
    const SolveResult r = solveInjection(makeDiscProblem(d), SolverKind::Equilibrium, {});
    ASSERT_EQ(r.status, SolveStatus::Converged) << r.message;
    ASSERT_GE(r.energyHistory.size(), 2u);
    const double scale = std::abs(r.energyHistory.front()) + 1e-12;
    for (size_t i = 1; i < r.energyHistory.size(); ++i)
        EXPECT_LE(r.energyHistory[i], r.energyHistory[i - 1] + 1e-12 * scale) << "iteration " << i;
}

TEST(Equilibrium, ConvergesQuadraticallyAtTheEnd) {
    // The residual of the last iterations: each at most ~ C * previous^2 (checked by the iteration
    // count from a loose to a tight tolerance: quadratic convergence needs only one or two more).
    DiscProblemOptions d;
    d.rings = 10;
    SolveOptions loose;
    loose.tolerance = 1e-4;
    SolveOptions tight;
    tight.tolerance = 1e-12;
    const auto a = solveInjection(makeDiscProblem(d), SolverKind::Equilibrium, loose);
    const auto b = solveInjection(makeDiscProblem(d), SolverKind::Equilibrium, tight);
    ASSERT_EQ(a.status, SolveStatus::Converged);
    ASSERT_EQ(b.status, SolveStatus::Converged);
    EXPECT_LE(b.iterations - a.iterations, 3);
}

TEST(Equilibrium, LooseToleranceMeetsTheAccuracyTarget) {
    // The benchmark's setting (tolerance 1e-4) against a solve to round-off: the accuracy
    // (RMS position error <= 1e-3 of the max displacement, volume error <= 1e-3 of dV). Exercises
    // the factorisation reuse (CG on the next iterates) and the exact-Hessian endgame.
    DiscProblemOptions d;
    d.rings = 13;
    const InjectionProblem p = makeDiscProblem(d);
    SolveOptions loose, tight;
    loose.tolerance = 1e-4;
    loose.volumeTolerance = 1e-3;
    tight.tolerance = 1e-12;
    const auto a = solveInjection(p, SolverKind::Equilibrium, loose);
    const auto b = solveInjection(p, SolverKind::Equilibrium, tight);
    ASSERT_EQ(a.status, SolveStatus::Converged) << a.message;
    ASSERT_EQ(b.status, SolveStatus::Converged) << b.message;
    EXPECT_LE(b.residual, 1e-12);
    const double rms = std::sqrt((a.x - b.x).rowwise().squaredNorm().mean());
    EXPECT_LE(rms, 1e-3 * maxDisplacement(p, b.x));
    EXPECT_LE(std::abs(a.volume - p.targetVolume), 1e-3 * d.injectedVolume);
    for (size_t i = 1; i < b.energyHistory.size(); ++i)
        EXPECT_LE(b.energyHistory[i], b.energyHistory[i - 1] + 1e-12 * std::abs(b.energyHistory.front())) << i;
}

TEST(Equilibrium, FixedParticlesNeverMove) {
    DiscProblemOptions d;
    d.rings = 10;
    const InjectionProblem p = makeDiscProblem(d);
    for (SolverKind k : {SolverKind::Equilibrium, SolverKind::Xpbd, SolverKind::PbdThesis}) {
        SolveOptions o;
        o.maxIterations = 200;
        const SolveResult r = solveInjection(p, k, o);
        for (int f : p.fixed)
            for (int c = 0; c < 3; ++c) EXPECT_EQ(r.x(f, c), p.closed.V(f, c)) << solverName(k);
    }
}

TEST(Equilibrium, BalloonWithHydrostaticPressure) {
    InjectionProblem p = makeBalloonProblem(3, 0.02, 3e-6, 50.0, 0.02);
    p.density = 1000.0;
    const SolveResult r = solveInjection(p, SolverKind::Equilibrium, {});
    ASSERT_EQ(r.status, SolveStatus::Converged) << r.message;
    EXPECT_NEAR(r.volume, p.targetVolume, 1e-6 * 3e-6);
}

TEST(Xpbd, LongRunAgreesWithEquilibrium) {
    DiscProblemOptions d;
    d.rings = 6;
    const InjectionProblem p = makeDiscProblem(d);
    const SolveResult eq = solveInjection(p, SolverKind::Equilibrium, {});
    SolveOptions o;
    o.timeStep = 2e-4;   // XPBD's fixed point is biased by O(dt^2): a small step for a tight comparison
    o.tolerance = 1e-5;
    o.maxIterations = 200000;
    const SolveResult xp = solveInjection(p, SolverKind::Xpbd, o);
    ASSERT_EQ(eq.status, SolveStatus::Converged) << eq.message;
    EXPECT_EQ(xp.status, SolveStatus::Converged) << xp.message << " residual " << xp.residual;
    const double rms = std::sqrt((xp.x - eq.x).rowwise().squaredNorm().mean());
    EXPECT_LT(rms, 5e-3 * maxDisplacement(p, eq.x)) << "rms " << rms;
    EXPECT_NEAR(xp.volume, p.targetVolume, 1e-6 * 2e-6);
    std::cout << "xpbd steps " << xp.iterations << " rms " << rms << " of " << maxDisplacement(p, eq.x) << "\n";
}

TEST(PbdThesis, ReachesTheVolumeAndStopsByTheThesisRule) {
    SolveOptions o;
    o.maxIterations = 20000;
    const auto r = solveDisc(SolverKind::PbdThesis, 8, o);
    EXPECT_EQ(r.status, SolveStatus::Converged) << r.message;
    EXPECT_NEAR(r.volume, 2e-6, 1e-6 * 2e-6 * 10);
}

TEST(Solvers, DeterministicAcrossThreadCounts) {
    for (SolverKind k : {SolverKind::Equilibrium, SolverKind::Xpbd}) {
        SolveOptions one, two;
        one.maxIterations = two.maxIterations = 300;
        two.threads = 2;
        const auto a = solveDisc(k, 8, one), b = solveDisc(k, 8, two);
        EXPECT_TRUE(a.x == b.x) << solverName(k);
    }
}

TEST(Solvers, InfeasibleVolumeIsReportedWithoutNaN) {
    // 1000 cm^3 into a ~30 cm^2 patch of stiff tissue.
    DiscProblemOptions d;
    d.radius = 0.031;
    d.rings = 8;
    d.injectedVolume = 1000e-6;
    d.stiffness = 5000.0;
    const InjectionProblem p = makeDiscProblem(d);
    for (SolverKind k : {SolverKind::Equilibrium, SolverKind::Xpbd, SolverKind::PbdThesis}) {
        SolveOptions o;
        o.maxIterations = 5000;
        const SolveResult r = solveInjection(p, k, o);
        EXPECT_EQ(r.status, SolveStatus::Infeasible) << solverName(k) << ": " << statusName(r.status);
        EXPECT_TRUE(r.x.allFinite());
        EXPECT_FALSE(r.message.empty());
        EXPECT_TRUE(std::isfinite(r.residual) && std::isfinite(r.pressure));
    }
}

TEST(Solvers, DegenerateTrianglesAndEdgesAreHandled) {
    DiscProblemOptions d;
    d.rings = 8;
    InjectionProblem p = makeDiscProblem(d);
    // Collapse an interior triangle to a point (zero-length edges, zero area) and invert another.
    const int a = p.closed.F(5, 0), b = p.closed.F(5, 1), c = p.closed.F(5, 2);
    p.closed.V.row(b) = p.closed.V.row(a);
    p.closed.V.row(c) = p.closed.V.row(a);
    p.targetVolume = closedVolume(p.closed.V, p.closed.F) + 2e-6;
    std::swap(p.closed.F(40, 1), p.closed.F(40, 2));
    p.targetVolume = closedVolume(p.closed.V, p.closed.F) + 2e-6;
    for (SolverKind k : {SolverKind::Equilibrium, SolverKind::Xpbd, SolverKind::PbdThesis}) {
        SolveOptions o;
        o.maxIterations = 2000;
        const SolveResult r = solveInjection(p, k, o);
        EXPECT_TRUE(r.x.allFinite()) << solverName(k);
        EXPECT_TRUE(std::isfinite(r.residual)) << solverName(k);
        EXPECT_NE(r.status, SolveStatus::Diverged) << solverName(k) << ": " << r.message;
    }
}

TEST(Solvers, InvalidInputIsAStatusNotACrash) {
    InjectionProblem p;
    const SolveResult r = solveInjection(p, SolverKind::Equilibrium, {});
    EXPECT_EQ(r.status, SolveStatus::InvalidInput);
    EXPECT_FALSE(r.message.empty());
    DiscProblemOptions d;
    d.rings = 4;
    p = makeDiscProblem(d);
    p.masses.resize(3);
    EXPECT_EQ(solveInjection(p, SolverKind::Xpbd, {}).status, SolveStatus::InvalidInput);
}

TEST(Solvers, CancelReturnsPromptly) {
    DiscProblemOptions d;
    d.rings = 20;
    const InjectionProblem p = makeDiscProblem(d);
    for (SolverKind k : {SolverKind::Xpbd, SolverKind::Equilibrium}) {
        std::atomic<bool> cancel{false};
        SolveOptions o;
        o.cancel = &cancel;
        o.tolerance = 1e-30;  // never converges by itself
        o.maxIterations = 100000000;
        int progressCalls = 0;
        o.onProgress = [&](const SolveProgress&) { ++progressCalls; };
        std::thread stopper([&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(200));
            cancel = true;
        });
        const auto t0 = std::chrono::steady_clock::now();
        const SolveResult r = solveInjection(p, k, o);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        stopper.join();
        if (r.status == SolveStatus::Converged) continue;  // Newton may reach the round-off floor first
        EXPECT_EQ(r.status, SolveStatus::Cancelled) << solverName(k) << " " << statusName(r.status);
        EXPECT_LT(s, 5.0);  // generous: the machine is shared
        EXPECT_TRUE(r.x.allFinite());
        EXPECT_GE(progressCalls, 1);
    }
}

TEST(Solvers, NamesRoundTrip) {
    for (SolverKind k : {SolverKind::PbdThesis, SolverKind::Xpbd, SolverKind::Equilibrium}) {
        SolverKind out;
        ASSERT_TRUE(parseSolverKind(solverName(k), out));
        EXPECT_EQ(out, k);
    }
    SolverKind out;
    EXPECT_FALSE(parseSolverKind("nope", out));
    EXPECT_STREQ(statusName(SolveStatus::Infeasible), "infeasible");
}

// Spring weights scale each spring's stiffness: weights of 2 everywhere are the stiffness doubled
// (the same equilibrium, in both solvers that honour them); the weights of Van Gelder's membrane
// move the disc's answer, and XPBD still agrees with the equilibrium on it; a malformed weight
// vector is a status, not a crash.
TEST(Solvers, SpringWeightsScaleEachSpring) {
    DiscProblemOptions d;
    d.rings = 5;
    InjectionProblem weighted = makeDiscProblem(d), doubled = weighted;
    const auto edges = weighted.edges.empty() ? uniqueEdges(weighted.closed.F) : weighted.edges;
    weighted.springWeights = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(edges.size()), 2.0);
    doubled.stiffness *= 2.0;
    const SolveResult a = solveInjection(weighted, SolverKind::Equilibrium, {}), b = solveInjection(doubled, SolverKind::Equilibrium, {});
    ASSERT_EQ(a.status, SolveStatus::Converged) << a.message;
    ASSERT_EQ(b.status, SolveStatus::Converged) << b.message;
    EXPECT_LT((a.x - b.x).cwiseAbs().maxCoeff(), 1e-9 * maxDisplacement(doubled, b.x));

    InjectionProblem membrane = makeDiscProblem(d);
    membrane.springWeights = membraneSpringWeights(membrane.closed.V, membrane.closed.F, edges);
    const SolveResult eq = solveInjection(membrane, SolverKind::Equilibrium, {});
    ASSERT_EQ(eq.status, SolveStatus::Converged) << eq.message;
    EXPECT_GT((eq.x - solveInjection(makeDiscProblem(d), SolverKind::Equilibrium, {}).x).cwiseAbs().maxCoeff(),
              1e-3 * maxDisplacement(membrane, eq.x));
    SolveOptions o;
    o.timeStep = 2e-4;
    o.tolerance = 1e-5;
    o.maxIterations = 200000;
    const SolveResult xp = solveInjection(membrane, SolverKind::Xpbd, o);
    EXPECT_EQ(xp.status, SolveStatus::Converged) << xp.message;
    EXPECT_LT(std::sqrt((xp.x - eq.x).rowwise().squaredNorm().mean()), 5e-3 * maxDisplacement(membrane, eq.x));

    const std::vector<Eigen::VectorXd> malformed = {Eigen::VectorXd::Ones(3), Eigen::VectorXd::Zero(static_cast<Eigen::Index>(edges.size()))};
    for (const Eigen::VectorXd& bad : malformed) {
        InjectionProblem p = makeDiscProblem(d);
        p.springWeights = bad;
        EXPECT_EQ(solveInjection(p, SolverKind::Equilibrium, {}).status, SolveStatus::InvalidInput);
    }
}

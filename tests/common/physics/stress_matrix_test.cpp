// The cheap part of the benchmark's stability stress matrix, and a small run-time-versus-error
// case, as correctness tests: no timing assertions, iteration caps instead of time budgets so the
// verdicts do not depend on the machine's load. The full matrix is planner-bench --only stress.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "planner/physics/injection.h"
#include "planner/physics/test_shapes.h"
#include "planner/physics/volume.h"

using namespace planner;
using namespace planner::physics;

namespace {

double volumeError(const InjectionProblem& p, const SolveResult& r, double dV) {
    return std::abs(closedVolume(r.x, p.closed.F) - p.targetVolume) / std::abs(dV);
}

// Pass = finite, and either converged within bounds or a status that says it did not, with a message.
void expectPass(const InjectionProblem& p, SolverKind kind, const SolveResult& r, double dV, const std::string& cell) {
    SCOPED_TRACE(cell + " / " + solverName(kind) + " / " + statusName(r.status) + " / " + r.message);
    ASSERT_TRUE(r.x.allFinite());
    ASSERT_TRUE(std::isfinite(r.volume));
    ASSERT_TRUE(std::isfinite(r.residual));
    if (r.status == SolveStatus::Converged) {
        EXPECT_LE(volumeError(p, r, dV), 1e-3);
        EXPECT_LE(r.maxStrain, p.maxStrain * (1 + 1e-9));
        if (kind != SolverKind::PbdThesis) {  // the thesis's rule ignores the residual
            EXPECT_LE(r.residual, 1e-4);
        }
    } else {
        EXPECT_FALSE(r.message.empty());
    }
}

SolveOptions capped(double dt, double damping) {
    SolveOptions o;
    o.timeStep = dt;
    o.damping = damping;
    o.tolerance = 1e-6;
    o.volumeTolerance = 1e-6;
    o.maxIterations = 400;
    o.timeBudgetSeconds = 1e9;  // caps by iterations only: deterministic
    return o;
}

InjectionProblem smallBalloon(double stiffness, double ratioOfV0) {
    InjectionProblem p = makeBalloonProblem(2, 0.02, 0.0, stiffness, 0.01);
    const double V0 = closedVolume(p.closed.V, p.closed.F);
    p.targetVolume = V0 * (1.0 + ratioOfV0);
    return p;
}

}  // namespace

TEST(StressMatrix, StiffnessAndVolumeExtremesStayFiniteAndHonest) {
    for (double k : {1.0, 50.0, 1e12})
        for (double ratio : {0.1, 20.0}) {
            const InjectionProblem p = smallBalloon(k, ratio);
            const double dV = p.targetVolume - closedVolume(p.closed.V, p.closed.F);
            const std::string cell = "k=" + std::to_string(k) + " dV/V0=" + std::to_string(ratio);
            expectPass(p, SolverKind::Equilibrium, solveInjection(p, SolverKind::Equilibrium, capped(0, 0)), dV, cell);
            for (double dt : {0.0, 1.0 / 60})
                for (double damping : {0.0, 0.9}) {
                    const std::string c = cell + " dt=" + std::to_string(dt) + " d=" + std::to_string(damping);
                    for (SolverKind kind : {SolverKind::Xpbd, SolverKind::PbdThesis})
                        expectPass(p, kind, solveInjection(p, kind, capped(dt, damping)), dV, c);
                }
        }
}

TEST(StressMatrix, TwentyTimesTheVolumeIsInfeasibleNotWrong) {
    const InjectionProblem p = smallBalloon(50.0, 20.0);  // strain ~1.8 needed, limit 1.0
    const SolveResult r = solveInjection(p, SolverKind::Equilibrium, capped(0, 0));
    ASSERT_TRUE(r.x.allFinite());
    EXPECT_EQ(r.status, SolveStatus::Infeasible) << r.message;
    EXPECT_FALSE(r.message.empty());
}

TEST(StressMatrix, DegenerateAndHostileInputs) {
    DiscProblemOptions d;
    d.rings = 8;
    d.injectedVolume = 0.5e-6;
    d.gravity = Vec3::Zero();
    const InjectionProblem disc = makeDiscProblem(d);
    std::vector<char> isFixed(size_t(disc.closed.V.rows()), 0);
    for (int f : disc.fixed) isFixed[size_t(f)] = 1;
    // An interior triangle (all three vertices free).
    int t = 0;
    for (Eigen::Index i = disc.closed.F.rows() / 4; i < disc.closed.F.rows(); ++i)
        if (!isFixed[size_t(disc.closed.F(i, 0))] && !isFixed[size_t(disc.closed.F(i, 1))] &&
            !isFixed[size_t(disc.closed.F(i, 2))]) {
            t = int(i);
            break;
        }
    const int a = disc.closed.F(t, 0), b = disc.closed.F(t, 1), c = disc.closed.F(t, 2);
    auto retarget = [&](InjectionProblem p) {
        p.targetVolume = closedVolume(p.closed.V, p.closed.F) + d.injectedVolume;
        return p;
    };
    std::vector<std::pair<std::string, InjectionProblem>> cases;
    {
        InjectionProblem p = disc;
        p.closed.V.row(a) = p.closed.V.row(b);
        cases.push_back({"zero-length edge", retarget(p)});
    }
    {
        InjectionProblem p = disc;
        p.closed.V.row(a) = 0.5 * (p.closed.V.row(b) + p.closed.V.row(c));
        cases.push_back({"zero-area triangle", retarget(p)});
    }
    {
        InjectionProblem p = disc;
        const Vec3 A = p.closed.V.row(a), B = p.closed.V.row(b), C = p.closed.V.row(c);
        const Vec3 foot = B + (A - B).dot(C - B) / (C - B).squaredNorm() * (C - B);
        p.closed.V.row(a) = (2.0 * foot - A).transpose();
        cases.push_back({"inverted triangle", retarget(p)});
    }
    {
        InjectionProblem p = disc;
        std::swap(p.closed.F(p.closed.F.rows() - 1, 1), p.closed.F(p.closed.F.rows() - 1, 2));
        cases.push_back({"flipped lid triangle", p});
    }
    {  // scrambled start: rest lengths from the clean disc, positions jittered by 0.3 of an edge
        InjectionProblem p = disc;
        for (int e = 0; e < p.closed.F.rows(); ++e)
            for (int k = 0; k < 3; ++k) {
                const int i = p.closed.F(e, k), j = p.closed.F(e, (k + 1) % 3);
                if (i < j) p.edges.push_back({i, j});
            }
        std::sort(p.edges.begin(), p.edges.end());
        p.edges.erase(std::unique(p.edges.begin(), p.edges.end()), p.edges.end());
        p.restLengths.resize(Eigen::Index(p.edges.size()));
        for (size_t e = 0; e < p.edges.size(); ++e)
            p.restLengths[Eigen::Index(e)] = (p.closed.V.row(p.edges[e][0]) - p.closed.V.row(p.edges[e][1])).norm();
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> u(-1, 1);
        const double h = 0.3 * p.restLengths.mean();
        for (Eigen::Index i = 0; i < p.closed.V.rows(); ++i)
            if (!isFixed[size_t(i)]) p.closed.V.row(i) += h * Vec3(u(rng), u(rng), u(rng)).transpose();
        cases.push_back({"scrambled start", p});
    }
    {  // huge pressure against weak springs
        InjectionProblem p = disc;
        p.stiffness = 1e-3;
        p.gravity = Vec3(0, -9.81, 0);
        p.density = 1e7;
        cases.push_back({"rho 1e7 against k 1e-3", p});
    }
    for (const auto& [name, p] : cases)
        for (SolverKind kind : {SolverKind::Equilibrium, SolverKind::Xpbd, SolverKind::PbdThesis})
            expectPass(p, kind, solveInjection(p, kind, capped(0.0, 0.1)), d.injectedVolume, name);
}

// A small run-time-versus-error case: against the equilibrium converged to 1e-10, the error of the
// equilibrium solver falls with its tolerance, and 1e-6 gives e_x <= 1e-3 and e_V <= 1e-3.
TEST(RunTimeVersusError, EquilibriumErrorFallsWithTolerance) {
    DiscProblemOptions d;
    d.rings = 10;
    d.gravity = Vec3::Zero();
    const InjectionProblem p = makeDiscProblem(d);
    SolveOptions ref;
    ref.tolerance = 1e-10;
    ref.volumeTolerance = 1e-10;
    ref.maxIterations = 300;
    const SolveResult r = solveInjection(p, SolverKind::Equilibrium, ref);
    ASSERT_EQ(r.status, SolveStatus::Converged) << r.message;
    const double maxDisp = (r.x - p.closed.V).rowwise().norm().maxCoeff();
    ASSERT_GT(maxDisp, 0.0);
    auto ex = [&](const SolveResult& s) {
        return std::sqrt((s.x - r.x).rowwise().squaredNorm().sum() / double(p.closed.V.rows() - p.fixed.size())) / maxDisp;
    };
    double previous = 1e300;
    for (double tol : {1e-2, 1e-4, 1e-6}) {
        SolveOptions o;
        o.tolerance = tol;
        o.volumeTolerance = tol;
        const SolveResult s = solveInjection(p, SolverKind::Equilibrium, o);
        ASSERT_EQ(s.status, SolveStatus::Converged) << s.message;
        EXPECT_LE(ex(s), previous * (1 + 1e-12) + 1e-15);
        previous = ex(s);
    }
    EXPECT_LE(previous, 1e-3);
    SolveOptions o;
    o.tolerance = 1e-6;
    o.volumeTolerance = 1e-6;
    const SolveResult s = solveInjection(p, SolverKind::Equilibrium, o);
    EXPECT_LE(volumeError(p, s, d.injectedVolume), 1e-3);
    // XPBD with more steps gets closer (no claim on how close: that is the benchmark's table).
    SolveOptions x = capped(0.0, 0.05);
    x.tolerance = 0.0;
    x.volumeTolerance = 0.0;
    x.maxIterations = 20;
    const double e20 = ex(solveInjection(p, SolverKind::Xpbd, x));
    x.maxIterations = 400;
    const double e400 = ex(solveInjection(p, SolverKind::Xpbd, x));
    EXPECT_LT(e400, e20);
}

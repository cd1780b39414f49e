// The stability stress matrix. Injection solvers: time step x stiffness (up to 1e12) x ΔV (up to
// 20 V0) x damping on a small balloon, then degenerate and hostile inputs. Force-based integrators:
// time step x stiffness x damping on a hanging grid, to show where each blows up.
#include <cmath>
#include <iostream>

#include "context.h"
#include "measure.h"
#include "planner/physics/integrators.h"
#include "planner/physics/volume.h"
#include "problems.h"
#include "stress_cells.h"

namespace planner::bench {
namespace {

using physics::SolverKind;

std::string dtName(double dt) { return dt == 0.0 ? "auto" : num(dt); }

void integratorMatrix(Context& ctx) {
    using physics::Integrator;
    Table t("Stress matrix, force-based integrators: hanging 12x12 grid (mass 0.1 kg), 2 s of simulated time",
            {"integrator", "dt s", "k N/m", "spring damping", "finite", "max strain", "energy change / (m g side)", "verdict"});
    const std::vector<double> dts = ctx.quick ? std::vector<double>{1e-3, 1e-2} : std::vector<double>{1e-4, 1e-3, 1e-2, 3e-2};
    const std::vector<double> ks = ctx.quick ? std::vector<double>{100, 1e4} : std::vector<double>{10, 100, 1e4, 1e6};
    const std::vector<double> dampings = ctx.quick ? std::vector<double>{0.0} : std::vector<double>{0.0, 0.1};
    int fails = 0;
    for (Integrator in : {Integrator::ExplicitEuler, Integrator::Midpoint, Integrator::RungeKutta4, Integrator::Verlet,
                          Integrator::VelocityVerlet, Integrator::SymplecticEuler})
        for (double dt : dts)
            for (double k : ks)
                for (double c : dampings) {
                    physics::MassSpringSystem s = physics::makeHangingGrid(12, 1.0, 0.1, k);
                    s.springDamping = c;
                    const double e0 = physics::totalEnergy(s);
                    const double eScale = s.mass.sum() * 9.81 * 1.0;  // m g side: the energy the grid can exchange
                    const int steps = std::min(20000, int(std::ceil(2.0 / dt)));
                    int blewUp = -1;
                    for (int i = 0; i < steps; ++i) {
                        physics::integrate(s, in, dt);
                        if (!s.x.allFinite() || s.x.cwiseAbs().maxCoeff() > 1e6) {
                            blewUp = i;
                            break;
                        }
                    }
                    double strain = 0.0;
                    for (size_t e = 0; e < s.springs.size() && blewUp < 0; ++e) {
                        const double L = s.restLength[Eigen::Index(e)];
                        strain = std::max(strain, std::abs((s.x.row(s.springs[e][0]) - s.x.row(s.springs[e][1])).norm() - L) / L);
                    }
                    const double drift = blewUp < 0 ? (physics::totalEnergy(s) - e0) / eScale : NAN;
                    std::string verdict = blewUp >= 0 ? "blew up at step " + std::to_string(blewUp) : strain > 1.0 ? "unstable (strain > 1)" : "stable";
                    // The integrators are the thesis's review, without guards: a blow-up is the finding,
                    // reported here; what must never happen is an unreported NaN.
                    t.add({physics::integratorName(in), num(dt), num(k), num(c), blewUp < 0 ? "yes" : "no (stopped)",
                           blewUp < 0 ? num(strain) : "-", blewUp < 0 ? num(drift) : "-", verdict});
                    fails += blewUp >= 0;
                }
    ctx.emit(t, "stress-integrators");
    ctx.note("Integrators that blew up (detected and stopped, not NaN in the output): " + std::to_string(fails) + " of " +
             std::to_string(t.rows().size()) + " cells.");
}

}  // namespace

void stressSection(Context& ctx) {
    Table t("Stress matrix, injection solvers: balloon (162 vertices) and disc (217 vertices)",
            {"case", "solver", "dt s", "k N/m", "dV/V0", "damping", "status", "iter", "finite", "max strain", "e_V", "verdict"});
    int fails = 0, cells = 0;
    const double budget = ctx.quick ? 0.1 : 0.3;
    auto cell = [&](const Problem& p, const std::string& label, SolverKind kind, double dt, double damping,
                    const std::string& ratio) {
        physics::SolveOptions o;
        o.timeStep = dt;
        o.damping = damping;
        o.tolerance = 1e-6;
        o.volumeTolerance = 1e-6;
        o.timeBudgetSeconds = budget;
        o.maxIterations = 20000;
        const physics::SolveResult r = physics::solveInjection(p.injection, kind, o);
        const Verdict v = judge(p, kind, r);
        const bool dynamic = kind != SolverKind::Equilibrium;
        t.add({label, physics::solverName(kind), dynamic ? dtName(dt) : "-", num(p.injection.stiffness), ratio,
               dynamic ? num(damping) : "-", v.status, num((long long)r.iterations), v.finite ? "yes" : "NO", num(v.maxStrain),
               num(v.eV), v.verdict});
        fails += !v.pass;
        ++cells;
    };
    const Problem base = balloon(2, 1.0);
    const double V0 = physics::closedVolume(base.injection.closed.V, base.injection.closed.F);
    const std::vector<double> ks = ctx.quick ? std::vector<double>{50, 1e12} : std::vector<double>{1, 50, 1e4, 1e8, 1e12};
    const std::vector<double> ratios = ctx.quick ? std::vector<double>{1, 20} : std::vector<double>{0.1, 1, 20};
    const std::vector<double> dts = ctx.quick ? std::vector<double>{0.0, 1.0 / 60} : std::vector<double>{0.0, 1.0 / 240, 1.0 / 60};
    const std::vector<double> dampings = ctx.quick ? std::vector<double>{0.1} : std::vector<double>{0.0, 0.1, 0.9};
    for (double k : ks)
        for (double ratio : ratios) {
            Problem p = base;
            p.injection.stiffness = k;
            p.deltaV = ratio * V0;
            p.injection.targetVolume = V0 + p.deltaV;
            cell(p, "balloon", SolverKind::Equilibrium, 0, 0, num(ratio));
            for (double dt : dts)
                for (double d : dampings) {
                    cell(p, "balloon", SolverKind::Xpbd, dt, d, num(ratio));
                    cell(p, "balloon", SolverKind::PbdThesis, dt, d, num(ratio));
                }
        }
    // Degenerate and hostile inputs, every solver, default knobs.
    const Problem disc = discPatch(8, 0.5);
    std::vector<std::pair<Problem, std::string>> hostile = {
        {withZeroLengthEdge(disc), "0.5 cm3"},
        {withZeroAreaTriangle(disc), "0.5 cm3"},
        {withInvertedTriangle(disc), "0.5 cm3"},
        {withFlippedLidTriangle(disc), "0.5 cm3"},
        {withScrambledStart(disc, 0.3), "0.5 cm3"},
        {withScrambledStart(base, 0.3), "1"},
        {withFlattenedStart(base), "1"},
    };
    {  // huge pressure against weak springs
        Problem weak = base;
        weak.injection.stiffness = 1e-4;
        weak.deltaV = 20 * V0;
        weak.injection.targetVolume = V0 + weak.deltaV;
        weak.name += " weak springs k=1e-4, 20 V0";
        hostile.push_back({weak, "20"});
        Problem heavy = withGravity(discPatch(8, 0.5), true);
        heavy.injection.density = 1e7;
        heavy.injection.stiffness = 1e-3;
        heavy.name += " rho=1e7 kg/m3, k=1e-3";
        hostile.push_back({heavy, "0.5 cm3"});
    }
    for (const auto& [p, ratio] : hostile)
        for (SolverKind kind : {SolverKind::Equilibrium, SolverKind::Xpbd, SolverKind::PbdThesis})
            cell(p, p.name, kind, 0.0, 0.1, ratio);
    ctx.emit(t, "stress-solvers");
    ctx.note("Stress matrix (injection solvers): " + std::to_string(cells) + " cells, " + std::to_string(fails) +
             " failing (non-finite, or converged outside the bounds, or a failure without a message).");
    std::cout << "\nstress: " << cells << " cells, " << fails << " failing\n";
    integratorMatrix(ctx);
}

}  // namespace planner::bench

// Run time against error: every solver over a sweep of its knobs, against the converged
// equilibrium, on the problems of the thesis's size. Pareto table, log-log plot, time to e_x <= 1e-2
// and 1e-3, and the ratio to the thesis's 5 s (2375 region vertices) / 15 s (8417).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

#include "context.h"
#include "measure.h"
#include "plot.h"
#include "problems.h"
#include "sweep.h"

namespace planner::bench {
namespace {

using physics::SolverKind;

struct Point {
    std::string solver, knobs, family;
    Measured m;
    Errors e;
};

std::vector<std::pair<std::string, physics::SolveOptions>> equilibriumSweep(bool quick) {
    std::vector<std::pair<std::string, physics::SolveOptions>> s;
    for (double tol : quick ? std::vector<double>{1e-2, 1e-4, 1e-6} : std::vector<double>{1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-8}) {
        physics::SolveOptions o;
        o.tolerance = tol;
        o.volumeTolerance = tol;
        s.push_back({"tol=" + num(tol), o});
    }
    return s;
}

}  // namespace

double thesisSeconds(long long regionVertices) {
    if (std::abs(double(regionVertices) / 2375.0 - 1.0) < 0.3) return 5.0;
    if (std::abs(double(regionVertices) / 8417.0 - 1.0) < 0.3) return 15.0;
    return 0.0;
}

std::vector<SweepPoint> sweepSolvers(const Problem& problem, const physics::SolveResult& reference, bool quick) {
    const double budget = quick ? 0.4 : 3.0;
    const int repeats = quick ? 1 : 3;
    std::vector<SweepPoint> points;
    auto run = [&](SolverKind kind, const std::string& family, const std::string& knobs, physics::SolveOptions o) {
        o.timeBudgetSeconds = budget;
        SweepPoint pt;
        pt.solver = physics::solverName(kind);
        pt.family = family;
        pt.knobs = knobs;
        pt.measured = measure(problem, kind, o, repeats);
        pt.errors = compare(problem, pt.measured.result, reference);
        points.push_back(pt);
    };
    for (const auto& [knobs, o] : equilibriumSweep(quick)) run(SolverKind::Equilibrium, "equilibrium", knobs, o);
    // XPBD: a fixed number of steps (residual stop off), two sweep counts per step, two dampings.
    const std::vector<int> steps = quick ? std::vector<int>{10, 100, 1000} : std::vector<int>{10, 30, 100, 300, 1000, 3000};
    for (int ips : quick ? std::vector<int>{4} : std::vector<int>{4, 16})
        for (double damping : quick ? std::vector<double>{0.05} : std::vector<double>{0.05, 0.3})
            for (int n : steps) {
                physics::SolveOptions o;
                o.tolerance = 0.0;
                o.volumeTolerance = 0.0;
                o.maxIterations = n;
                o.iterationsPerStep = ips;
                o.damping = damping;
                run(SolverKind::Xpbd, "xpbd it/step=" + std::to_string(ips) + " d=" + num(damping),
                    "steps=" + std::to_string(n) + " it/step=" + std::to_string(ips) + " d=" + num(damping), o);
            }
    // XPBD with its residual stop, as the module would run it.
    for (double tol : quick ? std::vector<double>{1e-3} : std::vector<double>{1e-2, 1e-3, 1e-4}) {
        physics::SolveOptions o;
        o.tolerance = tol;
        o.volumeTolerance = tol;
        run(SolverKind::Xpbd, "xpbd residual stop", "tol=" + num(tol), o);
    }
    // The thesis's PBD with its stop rule (sum of |dx| below a threshold, in metres).
    for (int ips : quick ? std::vector<int>{4, 32} : std::vector<int>{4, 16, 64})
        for (double stop : quick ? std::vector<double>{1e-6} : std::vector<double>{1e-5, 1e-7}) {
            physics::SolveOptions o;
            o.iterationsPerStep = ips;
            o.pbdStopThreshold = stop;
            run(SolverKind::PbdThesis, "pbd-thesis it/step=" + std::to_string(ips),
                "it/step=" + std::to_string(ips) + " stop=" + num(stop), o);
        }
    // Pareto front over (time, e_x).
    for (auto& p : points) {
        p.pareto = true;
        for (const auto& q : points)
            if (&q != &p && q.measured.seconds <= p.measured.seconds && q.errors.ex <= p.errors.ex &&
                (q.measured.seconds < p.measured.seconds || q.errors.ex < p.errors.ex))
                p.pareto = false;
    }
    return points;
}

double timeToReach(const std::vector<SweepPoint>& points, const std::string& solver, double ex, double eV) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& p : points)
        if (p.solver == solver && p.errors.finite && p.errors.ex <= ex && p.errors.eV <= eV)
            best = std::min(best, p.measured.seconds);
    return best;
}

void runTimeVsErrorSection(Context& ctx) {
    std::vector<Problem> problems;
    problems.push_back(discPatch(ctx.quick ? 13 : 28, 2.0));
    problems.push_back(balloon(ctx.quick ? 3 : 4, 5.0));
    problems.push_back(withMaxStrain(phantomCheek({}), 50.0));
    for (long long n : ctx.quick ? std::vector<long long>{kThesisSmall} : std::vector<long long>{kThesisSmall, kThesisLarge})
        if (auto p = headCheekOfSize(n, {})) problems.push_back(withMaxStrain(*p, 50.0));

    Table summary("Run time to reach an accuracy (median wall time; inf = not reached within the sweep)",
                  {"problem", "region V", "solver", "t(e_x<=1e-2) s", "t(e_x<=1e-3) s", "thesis s", "thesis/t(1e-3)"});
    for (const Problem& problem : problems) {
        const physics::SolveResult ref = referenceSolution(problem);
        std::cout << "\n[" << problem.name << "] reference: " << physics::statusName(ref.status) << ", residual "
                  << num(ref.residual) << ", " << ref.iterations << " Newton iterations, " << num(ref.seconds) << " s\n";
        const auto points = sweepSolvers(problem, ref, ctx.quick);
        Table t("Run time vs error: " + problem.name + " (" + std::to_string(problem.regionVertices) + " region vertices)",
                {"solver", "knobs", "status", "iter", "time s", "e_x", "e_V", "e_p", "residual", "pareto"});
        for (const auto& p : points)
            t.add({p.solver, p.knobs, physics::statusName(p.measured.result.status), num((long long)p.measured.result.iterations),
                   num(p.measured.seconds), num(p.errors.ex), num(p.errors.eV), num(p.errors.ep), num(p.errors.residual),
                   p.pareto ? "*" : ""});
        ctx.emit(t, "rte-" + problem.name);

        std::vector<Series> series;
        for (const auto& p : points) {
            auto it = std::find_if(series.begin(), series.end(), [&](const Series& s) { return s.name == p.family; });
            if (it == series.end()) {
                series.push_back({p.family, {}, {}, true});
                it = series.end() - 1;
            }
            it->x.push_back(std::max(p.measured.seconds, 1e-6));
            it->y.push_back(std::max(p.errors.ex, 1e-12));
        }
        for (auto& s : series) {  // a line needs x sorted
            std::vector<size_t> order(s.x.size());
            for (size_t i = 0; i < order.size(); ++i) order[i] = i;
            std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return s.x[a] < s.x[b]; });
            Series sorted{s.name, {}, {}, s.x.size() > 1};
            for (size_t i : order) sorted.x.push_back(s.x[i]), sorted.y.push_back(s.y[i]);
            s = sorted;
        }
        const std::string png = "rte-" + problem.name + ".png";
        if (writePlotPng(ctx.outDir + "/" + png, series,
                         {"Run time vs error: " + problem.name, "wall time (s)", "e_x (RMS / max displacement)", true, true, 900, 600}))
            ctx.note("![run time vs error, " + problem.name + "](benchmarks/" + png + ")");

        const double thesis = thesisSeconds(problem.regionVertices);
        for (const char* solver : {"equilibrium", "xpbd", "pbd-thesis"}) {
            const double t2 = timeToReach(points, solver, 1e-2, 1e-2), t3 = timeToReach(points, solver, 1e-3, 1e-3);
            summary.add({problem.name, num((long long)problem.regionVertices), solver, num(t2), num(t3),
                         thesis > 0 ? num(thesis) : "", thesis > 0 && std::isfinite(t3) ? num(thesis / t3) : ""});
        }
    }
    ctx.emit(summary, "rte-summary");
}

}  // namespace planner::bench

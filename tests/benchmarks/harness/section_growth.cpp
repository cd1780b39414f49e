// Growth with size: the equilibrium solver's time to e_x <= 1e-3 against the region's vertex
// count, with the fitted exponent; and the XPBD cost of one step (issue 4's per-iteration target).
#include <chrono>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

#include "context.h"
#include "measure.h"
#include "plot.h"
#include "problems.h"
#include "timing.h"

namespace planner::bench {
namespace {

struct GrowthRow {
    long long n = 0;
    double t3 = std::numeric_limits<double>::infinity();
    std::string how;
    double tol = 1e-6;  // the residual tolerance that got there
};

// Least-squares slope of log t against log n.
double fittedExponent(const std::vector<GrowthRow>& rows) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int m = 0;
    for (const auto& r : rows) {
        if (!std::isfinite(r.t3) || r.t3 <= 0) continue;
        const double x = std::log(double(r.n)), y = std::log(r.t3);
        sx += x, sy += y, sxx += x * x, sxy += x * y, ++m;
    }
    if (m < 2) return std::nan("");
    return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

double xpbdStepMs(const Problem& problem, int repeats) {
    physics::SolveOptions o;
    o.tolerance = 0.0;
    o.volumeTolerance = 0.0;
    o.maxIterations = 40;
    o.iterationsPerStep = 1;
    o.stabilisationPasses = 0;
    const Measured m = measure(problem, physics::SolverKind::Xpbd, o, repeats);
    return 1e3 * m.seconds / std::max(1, m.result.iterations);
}

}  // namespace

void growthSection(Context& ctx) {
    Table t("Growth with size: equilibrium time to e_x <= 1e-3 and e_V <= 1e-3 (median), XPBD cost per step",
            {"problem", "region V", "free V", "t(e_x<=1e-3) s", "how", "ref Newton it", "ref s", "xpbd ms/step (1 sweep)"});
    std::vector<Series> series;
    for (const std::string family : {"disc", "cheek"}) {
        std::vector<Problem> problems;
        if (family == "disc") {
            for (int rings : ctx.quick ? std::vector<int>{8, 13, 28} : std::vector<int>{13, 28, 53, 100})
                problems.push_back(discPatch(rings, 2.0));
        } else {
            for (long long n : ctx.quick ? std::vector<long long>{600, 1200} : std::vector<long long>{600, 1200, kThesisSmall, 4800, kThesisLarge, 20000}) {
                if (auto p = headCheekOfSize(n, {})) problems.push_back(withMaxStrain(*p, 50.0));
            }
        }
        std::vector<GrowthRow> rows;
        for (const Problem& p : problems) {
            const physics::SolveResult ref = referenceSolution(p);
            GrowthRow row;
            row.n = p.regionVertices;
            for (double tol : {1e-3, 1e-4, 1e-5, 1e-6, 1e-8}) {
                physics::SolveOptions o;
                o.tolerance = tol;
                o.volumeTolerance = tol;
                const Measured m = measure(p, physics::SolverKind::Equilibrium, o, ctx.quick ? 1 : 3);
                const Errors e = compare(p, m.result, ref);
                if (e.ex <= 1e-3 && e.eV <= 1e-3) {
                    row.t3 = m.seconds;
                    row.tol = tol;
                    row.how = "tol=" + num(tol) + " (e_x " + num(e.ex) + ")";
                    break;
                }
            }
            const double stepMs = xpbdStepMs(p, ctx.quick ? 1 : 3);
            t.add({p.name, num(row.n), num(p.freeVertices), num(row.t3), row.how, num((long long)ref.iterations),
                   num(ref.seconds), num(stepMs)});
            rows.push_back(row);
            std::cout << "." << std::flush;
        }
        if (family == "disc" && !ctx.quick) {
            // >= 100k vertices: one run to 1e-10; the time at which its residual first fell below
            // the tolerance that gave e_x <= 1e-3 on every smaller disc (read from the progress
            // reports, which come after every Newton iteration at this size).
            double needed = 1e-3;
            for (const auto& r : rows) needed = std::min(needed, r.tol);
            const Problem big = discPatch(183, 2.0);
            physics::SolveOptions o;
            o.tolerance = 1e-10;
            o.volumeTolerance = 1e-10;
            o.timeBudgetSeconds = 240.0;
            double reached = std::numeric_limits<double>::infinity();
            const auto start = std::chrono::steady_clock::now();
            o.onProgress = [&](const physics::SolveProgress& pr) {
                if (pr.residual <= needed && !std::isfinite(reached))
                    reached = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            };
            const physics::SolveResult r = physics::solveInjection(big.injection, physics::SolverKind::Equilibrium, o);
            GrowthRow row;
            row.n = big.regionVertices;
            row.t3 = reached;
            row.how = "residual<=" + num(needed) + " in a 1e-10 run (" + std::string(physics::statusName(r.status)) + ")";
            t.add({big.name, num(row.n), num(big.freeVertices), num(row.t3), row.how, num((long long)r.iterations),
                   num(r.seconds), num(xpbdStepMs(big, 1))});
            rows.push_back(row);
        }
        const double k = fittedExponent(rows);
        t.add({family + " fit", "", "", "t ~ N^" + num(k), "", "", "", ""});
        Series s{family, {}, {}, true};
        for (const auto& r : rows)
            if (std::isfinite(r.t3)) s.x.push_back(double(r.n)), s.y.push_back(r.t3);
        series.push_back(s);
    }
    ctx.emit(t, "growth");
    if (writePlotPng(ctx.outDir + "/growth.png", series,
                     {"Equilibrium: time to e_x <= 1e-3", "region vertices", "wall time (s)", true, true, 900, 600}))
        ctx.note("![growth with size](benchmarks/growth.png)");
}

}  // namespace planner::bench

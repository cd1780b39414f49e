#include "measure.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "planner/geometry/edges.h"
#include "planner/physics/volume.h"
#include "timing.h"

namespace planner::bench {

physics::SolveResult referenceSolution(const Problem& problem, double timeBudgetSeconds) {
    physics::SolveOptions o;
    o.tolerance = 1e-10;
    o.volumeTolerance = 1e-10;
    o.timeBudgetSeconds = timeBudgetSeconds;
    o.maxIterations = 300;  // Newton: more than this means it is not converging quadratically
    return physics::solveInjection(problem.injection, physics::SolverKind::Equilibrium, o);
}

Errors compare(const Problem& problem, const physics::SolveResult& run, const physics::SolveResult& ref) {
    Errors e;
    const physics::InjectionProblem& p = problem.injection;
    e.finite = run.x.allFinite() && std::isfinite(run.volume) && std::isfinite(run.pressure);
    std::vector<char> isFixed(static_cast<size_t>(p.closed.V.rows()), 0);
    for (int f : p.fixed) isFixed[static_cast<size_t>(f)] = 1;
    double sum = 0.0, maxDisp = 0.0;
    long long n = 0;
    for (Eigen::Index i = 0; i < p.closed.V.rows(); ++i) {
        if (isFixed[static_cast<size_t>(i)]) continue;
        sum += (run.x.row(i) - ref.x.row(i)).squaredNorm();
        maxDisp = std::max(maxDisp, (ref.x.row(i) - p.closed.V.row(i)).norm());
        ++n;
    }
    e.ex = n && maxDisp > 0 ? std::sqrt(sum / double(n)) / maxDisp : 0.0;
    const double V = physics::closedVolume(run.x, p.closed.F);
    e.eV = std::abs(V - p.targetVolume) / std::max(std::abs(problem.deltaV), 1e-300);
    e.ep = std::abs(run.pressure - ref.pressure) / std::max(std::abs(ref.pressure), 1e-300);
    e.residual = run.residual;
    return e;
}

Measured measure(const Problem& problem, physics::SolverKind kind, const physics::SolveOptions& options, int repeats,
                 double singleAbove) {
    Measured m;
    std::vector<double> times;
    for (int r = 0; r < std::max(1, repeats); ++r) {
        times.push_back(secondsOf([&] { m.result = physics::solveInjection(problem.injection, kind, options); }));
        if (times.back() > singleAbove) break;
    }
    std::sort(times.begin(), times.end());
    m.seconds = times[times.size() / 2];
    return m;
}

double maxEdgeStrain(const Problem& problem, const Vertices& x) {
    const physics::InjectionProblem& p = problem.injection;
    const auto edges = p.edges.empty() ? geometry::uniqueEdges(p.closed) : p.edges;
    double worst = 0.0;
    for (size_t e = 0; e < edges.size(); ++e) {
        const double L = p.restLengths.size() ? p.restLengths[Eigen::Index(e)]
                                              : (p.closed.V.row(edges[e][0]) - p.closed.V.row(edges[e][1])).norm();
        if (!(L > 0.0)) continue;  // a zero rest length has no strain; its force is k * length
        worst = std::max(worst, ((x.row(edges[e][0]) - x.row(edges[e][1])).norm() - L) / L);
    }
    return worst;
}

}  // namespace planner::bench

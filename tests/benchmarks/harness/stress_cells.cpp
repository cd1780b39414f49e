#include "stress_cells.h"

#include <cmath>
#include <random>

#include "measure.h"
#include "planner/geometry/edges.h"
#include "planner/physics/volume.h"

namespace planner::bench {
namespace {

// Rest lengths frozen from the rest shape, so the start positions can be changed alone.
Problem freezeRest(const Problem& in) {
    Problem out = in;
    physics::InjectionProblem& p = out.injection;
    if (p.edges.empty()) p.edges = geometry::uniqueEdges(p.closed);
    if (p.restLengths.size() == 0) {
        p.restLengths.resize(static_cast<Eigen::Index>(p.edges.size()));
        for (size_t e = 0; e < p.edges.size(); ++e)
            p.restLengths[static_cast<Eigen::Index>(e)] = (p.closed.V.row(p.edges[e][0]) - p.closed.V.row(p.edges[e][1])).norm();
    }
    return out;
}

// A free vertex of a patch triangle whose other two vertices are free too (away from the boundary).
int interiorTriangle(const Problem& p, std::vector<char>& isFixed) {
    isFixed.assign(static_cast<size_t>(p.injection.closed.V.rows()), 0);
    for (int f : p.injection.fixed) isFixed[static_cast<size_t>(f)] = 1;
    const auto& F = p.injection.closed.F;
    const int start = p.patchTriangles / 2;
    for (int t = start; t < p.patchTriangles; ++t)
        if (!isFixed[size_t(F(t, 0))] && !isFixed[size_t(F(t, 1))] && !isFixed[size_t(F(t, 2))]) return t;
    return 0;
}

}  // namespace

Verdict judge(const Problem& problem, physics::SolverKind kind, const physics::SolveResult& r) {
    Verdict v;
    v.finite = r.x.allFinite() && std::isfinite(r.volume) && std::isfinite(r.residual);
    v.status = physics::statusName(r.status);
    v.maxStrain = v.finite ? maxEdgeStrain(problem, r.x) : NAN;
    const double V = physics::closedVolume(r.x, problem.injection.closed.F);
    v.eV = std::abs(V - problem.injection.targetVolume) / std::max(std::abs(problem.deltaV), 1e-300);
    if (!v.finite) {
        v.verdict = "FAIL (non-finite)";
        v.pass = false;
    } else if (r.status == physics::SolveStatus::Converged) {
        const bool residualOk = kind == physics::SolverKind::PbdThesis || r.residual <= 1e-4;
        const bool ok = v.eV <= 1e-3 && residualOk && v.maxStrain <= problem.injection.maxStrain * (1 + 1e-9);
        v.verdict = ok ? "ok" : "FAIL (converged, out of bounds)";
        v.pass = ok;
    } else {
        v.pass = !r.message.empty();
        v.verdict = v.pass ? "flagged" : "FAIL (no message)";
    }
    return v;
}

Problem withZeroLengthEdge(const Problem& in) {
    Problem out = in;  // rest lengths from the (degenerate) input: one of them is 0
    std::vector<char> fixed;
    const int t = interiorTriangle(out, fixed);
    auto& V = out.injection.closed.V;
    const auto& F = out.injection.closed.F;
    V.row(F(t, 0)) = V.row(F(t, 1));
    out.injection.targetVolume = physics::closedVolume(V, F) + in.deltaV;
    out.name += " zero-length edge";
    return out;
}

Problem withZeroAreaTriangle(const Problem& in) {
    Problem out = in;
    std::vector<char> fixed;
    const int t = interiorTriangle(out, fixed);
    auto& V = out.injection.closed.V;
    const auto& F = out.injection.closed.F;
    V.row(F(t, 0)) = 0.5 * (V.row(F(t, 1)) + V.row(F(t, 2)));
    out.injection.targetVolume = physics::closedVolume(V, F) + in.deltaV;
    out.name += " zero-area triangle";
    return out;
}

Problem withInvertedTriangle(const Problem& in) {
    Problem out = in;
    std::vector<char> fixed;
    const int t = interiorTriangle(out, fixed);
    auto& V = out.injection.closed.V;
    const auto& F = out.injection.closed.F;
    const Vec3 a = V.row(F(t, 0)), b = V.row(F(t, 1)), c = V.row(F(t, 2));
    const Vec3 foot = b + (a - b).dot(c - b) / (c - b).squaredNorm() * (c - b);
    V.row(F(t, 0)) = (2.0 * foot - a).transpose();
    out.injection.targetVolume = physics::closedVolume(V, F) + in.deltaV;
    out.name += " inverted triangle";
    return out;
}

Problem withFlippedLidTriangle(const Problem& in) {
    Problem out = in;
    auto& F = out.injection.closed.F;
    const Eigen::Index t = F.rows() - 1;  // the last rows are the lid's (fan) triangles
    std::swap(F(t, 1), F(t, 2));
    out.name += " flipped lid triangle";
    return out;
}

Problem withScrambledStart(const Problem& in, double amplitude) {
    Problem out = freezeRest(in);
    auto& V = out.injection.closed.V;
    double mean = out.injection.restLengths.mean();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<char> fixed(static_cast<size_t>(V.rows()), 0);
    for (int f : out.injection.fixed) fixed[size_t(f)] = 1;
    for (Eigen::Index i = 0; i < V.rows(); ++i)
        if (!fixed[size_t(i)]) V.row(i) += amplitude * mean * Vec3(u(rng), u(rng), u(rng)).transpose();
    out.name += " scrambled start";
    return out;  // target volume unchanged: V0 + ΔV of the rest shape
}

Problem withFlattenedStart(const Problem& in) {
    Problem out = freezeRest(in);
    auto& V = out.injection.closed.V;
    std::vector<char> fixed(static_cast<size_t>(V.rows()), 0);
    for (int f : out.injection.fixed) fixed[size_t(f)] = 1;
    const double y0 = V.col(1).minCoeff();
    for (Eigen::Index i = 0; i < V.rows(); ++i)
        if (!fixed[size_t(i)]) V(i, 1) = y0 + 1e-3 * (V(i, 1) - y0);
    out.name += " flattened start";
    return out;
}

}  // namespace planner::bench

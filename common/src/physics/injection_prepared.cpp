#include "injection_prepared.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "planner/physics/hydrostatic.h"
#include "planner/physics/mesh_edges.h"
#include "planner/physics/vertex_areas.h"
#include "planner/physics/volume.h"

namespace planner::physics::detail {

std::string validate(const InjectionProblem& pb) {
    const Eigen::Index n = pb.closed.V.rows();
    if (n == 0 || pb.closed.F.rows() == 0) return "the closed model is empty";
    if (!pb.closed.V.allFinite()) return "the closed model has non-finite vertex coordinates";
    if (pb.closed.F.minCoeff() < 0 || pb.closed.F.maxCoeff() >= n) return "a triangle refers to a vertex that does not exist";
    if (pb.masses.size() != n) return "there must be one mass per vertex of the closed model";
    if (!pb.masses.allFinite() || (pb.masses.array() < 0).any()) return "masses must be finite and not negative";
    for (int f : pb.fixed)
        if (f < 0 || f >= n) return "a fixed vertex index is out of range";
    for (const auto& e : pb.edges)
        if (e[0] < 0 || e[1] < 0 || e[0] >= n || e[1] >= n) return "a spring refers to a vertex that does not exist";
    if (pb.restLengths.size() && pb.restLengths.size() != Eigen::Index(pb.edges.empty() ? uniqueEdges(pb.closed.F).size() : pb.edges.size()))
        return "there must be one rest length per spring";
    if (pb.restLengths.size() && (!pb.restLengths.allFinite() || (pb.restLengths.array() < 0).any()))
        return "rest lengths must be finite and not negative";
    if (!(pb.stiffness > 0.0) || !std::isfinite(pb.stiffness)) return "the stiffness must be a positive number (N/m)";
    if (pb.springWeights.size() && pb.springWeights.size() != Eigen::Index(pb.edges.empty() ? uniqueEdges(pb.closed.F).size() : pb.edges.size()))
        return "there must be one spring weight per edge";
    if (pb.springWeights.size() && !(pb.springWeights.array() > 0.0 && pb.springWeights.array() < 1e12).all())
        return "every spring weight must be a positive finite number";
    if (!pb.gravity.allFinite()) return "gravity must be finite";
    if (!std::isfinite(pb.density) || pb.density < 0.0) return "the fluid density must be finite and not negative";
    if (!std::isfinite(pb.targetVolume)) return "the target volume must be finite";
    if (!(pb.maxStrain > 0.0)) return "the strain limit must be positive";
    if (pb.bendingTriangles.rows() && (pb.bendingTriangles.minCoeff() < 0 || pb.bendingTriangles.maxCoeff() >= n))
        return "a bending triangle refers to a vertex that does not exist";
    if (!std::isfinite(pb.bendingStiffness) || pb.bendingStiffness < 0.0)
        return "the bending stiffness must be finite and not negative (N m)";
    if (pb.deepLayerNormals.rows() && pb.deepLayerNormals.rows() != n)
        return "there must be one deep-layer normal per vertex (or none)";
    if (pb.deepLayerNormals.rows() && !pb.deepLayerNormals.allFinite()) return "the deep-layer normals must be finite";
    if (!std::isfinite(pb.deepLayerAllowance) || !std::isfinite(pb.deepLayerStiffness) || pb.deepLayerStiffness < 0.0 ||
        !(pb.deepLayerSmoothing > 0.0) || !std::isfinite(pb.deepLayerSmoothing))
        return "the deep layer needs a finite allowance, a stiffness >= 0 and a positive smoothing";
    // Vertices no triangle uses (the outside ring of the bending hinges) must not move: nothing
    // would hold them.
    std::vector<char> used(size_t(n), 0), isFixed(size_t(n), 0);
    for (Eigen::Index t = 0; t < pb.closed.F.rows(); ++t)
        for (int c = 0; c < 3; ++c) used[size_t(pb.closed.F(t, c))] = 1;
    for (int f : pb.fixed) isFixed[size_t(f)] = 1;
    for (Eigen::Index i = 0; i < n; ++i)
        if (!used[size_t(i)] && !isFixed[size_t(i)]) return "a vertex outside the closed model's triangles is not fixed";
    return {};
}

PreparedProblem prepare(const InjectionProblem& pb) {
    const std::string why = validate(pb);
    if (!why.empty()) throw std::invalid_argument("injection problem: " + why);
    PreparedProblem P;
    P.problem = &pb;
    const Vertices& X = pb.closed.V;
    const Eigen::Index n = X.rows();
    P.edges = pb.edges.empty() ? uniqueEdges(pb.closed.F) : pb.edges;
    P.rest.resize(Eigen::Index(P.edges.size()));
    for (size_t e = 0; e < P.edges.size(); ++e)
        P.rest(Eigen::Index(e)) = pb.restLengths.size() ? pb.restLengths(Eigen::Index(e))
                                                        : (X.row(P.edges[e][0]) - X.row(P.edges[e][1])).norm();
    P.k = pb.springWeights.size() ? Eigen::VectorXd(pb.stiffness * pb.springWeights)
                                  : Eigen::VectorXd::Constant(P.rest.size(), pb.stiffness);
    P.meanRest = P.rest.size() ? P.rest.mean() : 0.0;
    if (!(P.meanRest > 0.0)) {  // all springs of zero length: fall back to the model's size
        const Vec3 ext = X.colwise().maxCoeff() - X.colwise().minCoeff();
        P.meanRest = std::max(ext.norm() / std::sqrt(double(n)), 1e-9);
    }
    P.freeIndex.assign(size_t(n), 0);
    for (int f : pb.fixed) P.freeIndex[size_t(f)] = -1;
    for (Eigen::Index i = 0; i < n; ++i)
        if (P.freeIndex[size_t(i)] == 0) {
            if (!(pb.masses(i) > 0.0))
                throw std::invalid_argument("injection problem: a movable vertex has zero mass");
            P.freeIndex[size_t(i)] = int(P.freeVertices.size());
            P.freeVertices.push_back(int(i));
        }
    P.gravityLoad.setZero(n, 3);
    for (int i : P.freeVertices) P.gravityLoad.row(i) = pb.masses(i) * pb.gravity.transpose();
    P.origin = X.colwise().mean().transpose();
    P.V0 = closedVolume(X, pb.closed.F, P.origin);
    setTargetVolume(P, pb.targetVolume);
    P.hydrostatic = pb.density > 0.0 && pb.gravity.squaredNorm() > 0.0;
    P.potential = P.hydrostatic && pb.hydrostaticModel == HydrostaticModel::Potential;
    if (pb.bendingStiffness > 0.0 && pb.bendingTriangles.rows()) {
        for (auto& h : bendingHinges(X, pb.bendingTriangles)) {
            bool moves = false;
            for (int v : h.v) moves = moves || P.freeIndex[size_t(v)] >= 0;
            if (moves) P.hinges.push_back(h);  // a hinge of fixed vertices only is a constant
        }
    }
    if (pb.deepLayerNormals.rows() && pb.deepLayerStiffness > 0.0) {
        const Eigen::VectorXd A = vertexAreas(X, pb.closed.F);
        std::vector<double> w;
        for (int i : P.freeVertices)
            if (pb.deepLayerNormals.row(i).squaredNorm() > 0.0 && A(i) > 0.0) {
                P.deepVertices.push_back(i);
                w.push_back(pb.deepLayerStiffness * A(i));
            }
        P.deepWeight = Eigen::Map<Eigen::VectorXd>(w.data(), Eigen::Index(w.size()));
    }
    return P;
}

void setTargetVolume(PreparedProblem& P, double targetVolume) {
    P.dV = targetVolume - P.V0;
    const double tiny = std::max(1e-9 * std::abs(targetVolume), 1e-3 * std::pow(P.meanRest, 3));
    P.volumeScale = std::max(std::abs(P.dV), tiny);
}

DeepPenalty deepPenalty(double s, double eps) {
    DeepPenalty d;
    if (s <= 0.0) return d;
    if (s < eps) {
        d.value = s * s * s / (6.0 * eps);
        d.slope = s * s / (2.0 * eps);
        d.curvature = s / eps;
    } else {
        d.value = 0.5 * s * s - 0.5 * eps * s + eps * eps / 6.0;
        d.slope = s - 0.5 * eps;
        d.curvature = 1.0;
    }
    return d;
}

double smoothTerms(const PreparedProblem& P, const Vertices& x, Vertices* grad) {
    const auto& pb = *P.problem;
    double e = 0.0;
    if (P.potential) e += hydrostaticPotential(x, pb.closed.F, pb.density, pb.gravity, P.origin, grad);
    if (!P.hinges.empty()) e += bendingEnergy(P.hinges, pb.closed.V, x, pb.bendingStiffness, grad);
    for (size_t k = 0; k < P.deepVertices.size(); ++k) {
        const int i = P.deepVertices[k];
        const Vec3 n = pb.deepLayerNormals.row(i).transpose();
        const double s = -n.dot((x.row(i) - pb.closed.V.row(i)).transpose()) - pb.deepLayerAllowance;
        const DeepPenalty d = deepPenalty(s, pb.deepLayerSmoothing);
        const double w = P.deepWeight(Eigen::Index(k));
        e += w * d.value;
        if (grad && d.slope != 0.0) grad->row(i) -= (w * d.slope) * n.transpose();
    }
    return e;
}

void externalLoad(const PreparedProblem& P, const Vertices& x, Vertices& fext) {
    fext = P.gravityLoad;
    if (!P.hydrostatic || P.potential) return;
    const auto& pb = *P.problem;
    Vertices h;
    hydrostaticForces(x, pb.closed.F, vertexAreas(x, pb.closed.F), pb.density, pb.gravity, h);
    for (int i : P.freeVertices) fext.row(i) += h.row(i);
}

double energyAndGradient(const PreparedProblem& P, const Vertices& x, const Vertices& fext, Vertices& grad) {
    grad = -fext;
    double e = -(fext.cwiseProduct(x - P.problem->closed.V)).sum();
    for (size_t s = 0; s < P.edges.size(); ++s) {
        const int i = P.edges[s][0], j = P.edges[s][1];
        const Vec3 d = x.row(i) - x.row(j);
        const double l = d.norm(), L = P.rest(Eigen::Index(s)), k = P.k(Eigen::Index(s));
        e += 0.5 * k * (l - L) * (l - L);
        if (l > 1e-14) {  // zero-length edge: no direction, no force (the degenerate guard)
            const Vec3 f = (k * (l - L) / l) * d;
            grad.row(i) += f.transpose();
            grad.row(j) -= f.transpose();
        }
    }
    return e + smoothTerms(P, x, &grad);
}

double energy(const PreparedProblem& P, const Vertices& x, const Vertices& fext) {
    double e = -(fext.cwiseProduct(x - P.problem->closed.V)).sum();
    for (size_t s = 0; s < P.edges.size(); ++s) {
        const double l = (x.row(P.edges[s][0]) - x.row(P.edges[s][1])).norm() - P.rest(Eigen::Index(s));
        e += 0.5 * P.k(Eigen::Index(s)) * l * l;
    }
    return e + smoothTerms(P, x, nullptr);
}

Residual staticResidual(const PreparedProblem& P, const Vertices& x) {
    Vertices fext, gE, gV;
    externalLoad(P, x, fext);
    energyAndGradient(P, x, fext, gE);
    Residual r;
    r.volume = closedVolumeGradient(x, P.problem->closed.F, gV, P.origin);
    double gg = 0.0, ge = 0.0, ff = 0.0;
    for (int i : P.freeVertices) {
        gg += gV.row(i).squaredNorm();
        ge += gV.row(i).dot(gE.row(i));
        ff += fext.row(i).squaredNorm();
    }
    r.pressure = gg > 0.0 ? ge / gg : 0.0;
    double rr = 0.0;
    for (int i : P.freeVertices) rr += (gE.row(i) - r.pressure * gV.row(i)).squaredNorm();
    const double scale = std::sqrt(ff) + P.problem->stiffness * P.meanRest * std::sqrt(double(std::max<size_t>(1, P.freeVertices.size())));
    r.value = std::sqrt(rr) / scale;
    r.volumeError = std::abs(r.volume - P.problem->targetVolume) / P.volumeScale;
    return r;
}

double maxStrain(const PreparedProblem& P, const Vertices& x) {
    double s = 0.0;
    for (size_t e = 0; e < P.edges.size(); ++e) {
        const double L = P.rest(Eigen::Index(e));
        if (L <= 0.0) continue;
        s = std::max(s, ((x.row(P.edges[e][0]) - x.row(P.edges[e][1])).norm() - L) / L);
    }
    return s;
}

double progressFraction(double r0, double r, double tol) {
    if (!(r0 > tol) || !(r > 0.0)) return r <= tol ? 1.0 : 0.0;
    return std::clamp(std::log(r0 / r) / std::log(r0 / tol), 0.0, 1.0);
}

std::string infeasibleMessage(const PreparedProblem& P, double strain) {
    std::ostringstream s;
    s.precision(3);
    s << "The requested volume (" << P.dV * 1e6 << " cm³) cannot be injected into this region: the tissue would "
      << "have to stretch by " << (std::isfinite(strain) ? strain * 100.0 : 1e9) << " % or more (limit "
      << P.problem->maxStrain * 100.0 << " %). Reduce the volume, enlarge the region or lower the stiffness.";
    return s.str();
}

}  // namespace planner::physics::detail

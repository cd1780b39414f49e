// The direct quasi-static equilibrium solver:
//   min E(x) = sum_e k_e/2 (|x_i - x_j| - L_e)^2 - f_ext . x   s.t.  V(x) = Vt,  x_fixed = X_fixed
// by Newton on the KKT system [H  -g; -g^T  0] (H = Hessian of the Lagrangian E - p (V - Vt) over
// the free coordinates, g = grad V). The single volume row is eliminated by a Schur complement: two
// solves with one sparse LDL^T factorisation. Every iterate is pulled back onto V = Vt along grad V
// (a second-order correction), so the merit function is the energy itself and the line search is
// plain backtracking on E.
// The factorised matrix M is the Hessian with the compressed springs' negative transverse
// stiffness dropped (projected Newton: fewer iterations from a far start than the exact Hessian).
// The factorisation is ~90 % of an iteration's cost, so M also serves the next iterates as the
// preconditioner of a projected CG on the Newton system (inexact Newton, loose early); below a
// small residual the CG runs on the exact Hessian, which restores the fast final convergence.
// When M is not usable (factorisation fails, or the step is not a descent direction on the
// constraint) a growing Levenberg-Marquardt shift is added. The column hydrostatic load is
// re-evaluated at every iterate (lagged); the potential one (E_h), bending and the deep layer are
// part of E with their exact Hessians (E_h's is indefinite but small next to the springs': it is
// kept in the projected matrix too).
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "injection_prepared.h"
#include "planner/physics/hydrostatic.h"
#include "planner/physics/volume.h"
#include "sparse_cholesky.h"

namespace planner::physics::detail {
// Named, not anonymous: EquilibriumStructure (declared in a header) holds a Newton.
namespace equilibrium {

using SpMat = Eigen::SparseMatrix<double>;
using Mat3 = Eigen::Matrix3d;

Mat3 skew(const Vec3& v) {
    Mat3 m;
    m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return m;
}

// The lower triangle of a 3x3-blocked symmetric matrix over the free vertices, with the position
// of every block entry precomputed so that assembly is a scatter with no search or sort.
class BlockPattern {
public:
    void build(int nFree, const std::vector<std::array<int, 2>>& pairs) {
        n_ = nFree;
        std::vector<Eigen::Triplet<double>> t;
        t.reserve(size_t(nFree) * 6 + pairs.size() * 9);
        for (int v = 0; v < nFree; ++v)
            for (int b = 0; b < 3; ++b)
                for (int a = b; a < 3; ++a) t.emplace_back(3 * v + a, 3 * v + b, 0.0);
        for (const auto& p : pairs) {  // p[0] > p[1]
            for (int b = 0; b < 3; ++b)
                for (int a = 0; a < 3; ++a) t.emplace_back(3 * p[0] + a, 3 * p[1] + b, 0.0);
        }
        M.resize(3 * nFree, 3 * nFree);
        M.setFromTriplets(t.begin(), t.end());
        M.makeCompressed();
        diag_.resize(size_t(nFree));
        for (int v = 0; v < nFree; ++v)
            for (int b = 0; b < 3; ++b) diag_[size_t(v)][size_t(b)] = find(3 * v + b, 3 * v + b);
        slot_.clear();
        off_.resize(pairs.size());
        for (size_t s = 0; s < pairs.size(); ++s) {
            slot_[key(pairs[s][0], pairs[s][1])] = int(s);
            for (int b = 0; b < 3; ++b) off_[s][size_t(b)] = find(3 * pairs[s][0], 3 * pairs[s][1] + b);
        }
    }
    int slotOf(int I, int J) const {  // I != J
        const auto it = slot_.find(key(std::max(I, J), std::min(I, J)));
        return it == slot_.end() ? -1 : it->second;
    }
    void zero() { std::fill(M.valuePtr(), M.valuePtr() + M.nonZeros(), 0.0); }
    void addDiag(int I, const Mat3& B) {
        double* v = M.valuePtr();
        for (int b = 0; b < 3; ++b)
            for (int a = b; a < 3; ++a) v[diag_[size_t(I)][size_t(b)] + (a - b)] += B(a, b);
    }
    // Adds B at block (row I, col J), I != J, `slot` = slotOf(I, J).
    void addOff(int I, int J, int slot, const Mat3& B) {
        double* v = M.valuePtr();
        const auto& o = off_[size_t(slot)];
        if (I > J) {
            for (int b = 0; b < 3; ++b)
                for (int a = 0; a < 3; ++a) v[o[size_t(b)] + a] += B(a, b);
        } else {
            for (int b = 0; b < 3; ++b)
                for (int a = 0; a < 3; ++a) v[o[size_t(b)] + a] += B(b, a);
        }
    }
    void shiftDiagonal(double mu) {
        double* v = M.valuePtr();
        for (int I = 0; I < n_; ++I)
            for (int b = 0; b < 3; ++b) v[diag_[size_t(I)][size_t(b)]] += mu;
    }
    SpMat M;

private:
    static long long key(int a, int b) { return (long long)a << 32 | (unsigned)b; }
    int find(int row, int col) const {
        const int* outer = M.outerIndexPtr();
        const int* inner = M.innerIndexPtr();
        const int* p = std::lower_bound(inner + outer[col], inner + outer[col + 1], row);
        return int(p - inner);
    }
    int n_ = 0;
    std::vector<std::array<int, 3>> diag_;
    std::vector<std::array<int, 3>> off_;
    std::unordered_map<long long, int> slot_;
};

// Everything here but the per-solve bookkeeping (counters, the watch) depends on the problem's
// structure only, not on its target volume: an EquilibriumSession keeps one Newton across solves
// (the sparsity pattern and its slots, CHOLMOD's symbolic analysis, the predictor's factor).
struct Newton {
    const PreparedProblem& P;
    const InjectionProblem& pb;
    Watch* watch_ = nullptr;  // the running solve's (begin())
    Watch& watch() const { return *watch_; }
    int nf;
    BlockPattern H;
    std::vector<int> edgeSlot;                 // per spring, -1 if not both free
    std::vector<std::array<int, 3>> triSlot;   // per triangle: slots of (0,1), (1,2), (2,0)
    std::vector<std::array<int, 16>> hingeSlot;  // per hinge: slot of corner pair (a, b) at 4 a + b
    SparseCholesky factor;
    int totalIterations = 0;
    int factorisations = 0;
    std::vector<double> energies;

    Newton(const PreparedProblem& p, bool supernodal)
        : P(p), pb(*p.problem), nf(int(p.freeVertices.size())), factor(supernodal) {
        std::vector<std::array<int, 2>> pairs;
        auto addPair = [&](int a, int b) {
            const int I = P.freeIndex[size_t(a)], J = P.freeIndex[size_t(b)];
            if (I < 0 || J < 0 || I == J) return;
            pairs.push_back({std::max(I, J), std::min(I, J)});
        };
        for (const auto& e : P.edges) addPair(e[0], e[1]);
        for (const auto& h : P.hinges)
            for (int a = 0; a < 4; ++a)
                for (int b = a + 1; b < 4; ++b) addPair(h.v[size_t(a)], h.v[size_t(b)]);
        const Triangles& F = pb.closed.F;
        for (Eigen::Index t = 0; t < F.rows(); ++t)
            for (int c = 0; c < 3; ++c) addPair(F(t, c), F(t, (c + 1) % 3));
        std::sort(pairs.begin(), pairs.end());
        pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
        H.build(nf, pairs);
        edgeSlot.resize(P.edges.size());
        for (size_t e = 0; e < P.edges.size(); ++e) {
            const int I = P.freeIndex[size_t(P.edges[e][0])], J = P.freeIndex[size_t(P.edges[e][1])];
            edgeSlot[e] = (I >= 0 && J >= 0 && I != J) ? H.slotOf(I, J) : -1;
        }
        hingeSlot.resize(P.hinges.size());
        for (size_t h = 0; h < P.hinges.size(); ++h)
            for (int a = 0; a < 4; ++a)
                for (int b = 0; b < 4; ++b) {
                    const int I = P.freeIndex[size_t(P.hinges[h].v[size_t(a)])], J = P.freeIndex[size_t(P.hinges[h].v[size_t(b)])];
                    hingeSlot[h][size_t(4 * a + b)] = (I >= 0 && J >= 0 && I != J) ? H.slotOf(I, J) : -1;
                }
        triSlot.resize(size_t(F.rows()));
        for (Eigen::Index t = 0; t < F.rows(); ++t)
            for (int c = 0; c < 3; ++c) {
                const int I = P.freeIndex[size_t(F(t, c))], J = P.freeIndex[size_t(F(t, (c + 1) % 3))];
                triSlot[size_t(t)][size_t(c)] = (I >= 0 && J >= 0 && I != J) ? H.slotOf(I, J) : -1;
            }
    }

    // H = K(x) - p Hess V(x) (+ mu I). projected: spring blocks with their negative transverse part
    // dropped (PSD), for compressed springs.
    void assemble(const Vertices& x, double p, bool projected, double mu) {
        H.zero();
        for (size_t e = 0; e < P.edges.size(); ++e) {
            const int i = P.edges[e][0], j = P.edges[e][1];
            const double k = P.k(Eigen::Index(e));
            const int I = P.freeIndex[size_t(i)], J = P.freeIndex[size_t(j)];
            if (I < 0 && J < 0) continue;
            const Vec3 d = x.row(i) - x.row(j);
            const double l = d.norm();
            Mat3 B;
            if (l > 1e-14) {
                const Vec3 n = d / l;
                double c = 1.0 - P.rest(Eigen::Index(e)) / l;
                if (projected) c = std::max(c, 0.0);
                B = k * (n * n.transpose() + c * (Mat3::Identity() - n * n.transpose()));
            } else {
                B = k * Mat3::Identity();  // zero-length edge: isotropic stiffness, no direction to prefer
            }
            if (I >= 0) H.addDiag(I, B);
            if (J >= 0) H.addDiag(J, B);
            if (edgeSlot[e] >= 0) H.addOff(I, J, edgeSlot[e], -B);
        }
        if (p != 0.0) {
            const Triangles& F = pb.closed.F;
            for (Eigen::Index t = 0; t < F.rows(); ++t) {
                for (int c = 0; c < 3; ++c) {
                    const int s = triSlot[size_t(t)][size_t(c)];
                    if (s < 0) continue;
                    // d2V / dp_a dp_b = -[p_c]x / 6 for (a, b, c) in cyclic order.
                    const int a = F(t, c), b = F(t, (c + 1) % 3), cc = F(t, (c + 2) % 3);
                    const Vec3 pc = x.row(cc).transpose() - P.origin;
                    H.addOff(P.freeIndex[size_t(a)], P.freeIndex[size_t(b)], s, (p / 6.0) * skew(pc));
                }
            }
        }
        addSmoothTerms(x);
        if (mu > 0.0) H.shiftDiagonal(mu);
    }

    // The Hessians of bending (constant), the deep layer (diagonal blocks) and E_h.
    void addSmoothTerms(const Vertices& x) {
        const double D = pb.bendingStiffness;
        for (size_t h = 0; h < P.hinges.size(); ++h) {
            const auto& hg = P.hinges[h];
            for (int a = 0; a < 4; ++a) {
                const int I = P.freeIndex[size_t(hg.v[size_t(a)])];
                if (I < 0) continue;
                for (int b = 0; b < 4; ++b) {
                    const double c = D * hg.weight * hg.k[size_t(a)] * hg.k[size_t(b)];
                    const int J = P.freeIndex[size_t(hg.v[size_t(b)])];
                    if (I == J) H.addDiag(I, c * Mat3::Identity());
                    else if (a < b && hingeSlot[h][size_t(4 * a + b)] >= 0)
                        H.addOff(I, J, hingeSlot[h][size_t(4 * a + b)], c * Mat3::Identity());
                }
            }
        }
        for (size_t k = 0; k < P.deepVertices.size(); ++k) {
            const int i = P.deepVertices[k];
            const Vec3 n = pb.deepLayerNormals.row(i).transpose();
            const double s = -n.dot((x.row(i) - pb.closed.V.row(i)).transpose()) - pb.deepLayerAllowance;
            const double c = deepPenalty(s, pb.deepLayerSmoothing).curvature;
            if (c > 0.0) H.addDiag(P.freeIndex[size_t(i)], (P.deepWeight(Eigen::Index(k)) * c) * (n * n.transpose()));
        }
        if (P.potential) {
            const Triangles& F = pb.closed.F;
            std::array<Mat3, 9> B;
            for (Eigen::Index t = 0; t < F.rows(); ++t) {
                int I[3];
                bool any = false;
                for (int c = 0; c < 3; ++c) any |= (I[c] = P.freeIndex[size_t(F(t, c))]) >= 0;
                if (!any) continue;
                hydrostaticPotentialTriangleHessian(x, F, t, pb.density, pb.gravity, P.origin, B);
                for (int c = 0; c < 3; ++c) {
                    if (I[c] >= 0) H.addDiag(I[c], B[size_t(4 * c)]);
                    const int d = (c + 1) % 3, s = triSlot[size_t(t)][size_t(c)];
                    if (s >= 0) H.addOff(I[c], I[d], s, B[size_t(3 * c + d)]);
                }
            }
        }
    }

    void toFree(const Vertices& G, Eigen::VectorXd& g) const {
        g.resize(3 * nf);
        for (int I = 0; I < nf; ++I) g.segment<3>(3 * I) = G.row(P.freeVertices[size_t(I)]).transpose();
    }
    void addFree(Vertices& x, const Eigen::VectorXd& d, double s) const {
        for (int I = 0; I < nf; ++I) x.row(P.freeVertices[size_t(I)]) += s * d.segment<3>(3 * I).transpose();
    }

    // Pull x back onto V = target along grad V (free vertices only). False if |grad V| ~ 0.
    bool restore(Vertices& x, double target) const {
        Vertices gV;
        Eigen::VectorXd g;
        for (int it = 0; it < 8; ++it) {
            const double V = closedVolumeGradient(x, pb.closed.F, gV, P.origin);
            const double c = V - target;
            if (std::abs(c) <= 1e-14 * P.volumeScale) return true;
            toFree(gV, g);
            const double gg = g.squaredNorm();
            if (!(gg > 1e-30 * std::pow(P.meanRest, 4))) return false;
            addFree(x, g, -c / gg);
        }
        return std::abs(closedVolume(x, pb.closed.F, P.origin) - target) <= 1e-10 * P.volumeScale;
    }

    // Predictor: a k-weighted graph Laplacian (+ the bending Hessian) pushed by grad V, scaled to
    // reach the target. The Laplacian depends on the structure only: factorised on first use.
    void factorPredictor() {
        std::vector<Eigen::Triplet<double>> t;
        const double k = pb.stiffness;
        for (size_t e = 0; e < P.edges.size(); ++e) {
            const int I = P.freeIndex[size_t(P.edges[e][0])], J = P.freeIndex[size_t(P.edges[e][1])];
            const double ke = P.k(Eigen::Index(e));
            if (I >= 0) t.emplace_back(I, I, ke);
            if (J >= 0) t.emplace_back(J, J, ke);
            if (I >= 0 && J >= 0 && I != J) t.emplace_back(I, J, -ke), t.emplace_back(J, I, -ke);
        }
        // With bending: its (constant, scalar-per-pair) Hessian too, so that the predicted shape is
        // a plate's, not a membrane's (which would start Newton with a steep rim far from a clamped one).
        const double D = pb.bendingStiffness;
        for (const auto& h : P.hinges)
            for (int a = 0; a < 4; ++a) {
                const int I = P.freeIndex[size_t(h.v[size_t(a)])];
                if (I < 0) continue;
                for (int b = 0; b < 4; ++b) {
                    const int J = P.freeIndex[size_t(h.v[size_t(b)])];
                    if (J >= 0) t.emplace_back(I, J, D * h.weight * h.k[size_t(a)] * h.k[size_t(b)]);
                }
            }
        for (int I = 0; I < nf; ++I) t.emplace_back(I, I, 1e-9 * k);  // free-floating parts stay solvable
        SpMat L(nf, nf);
        L.setFromTriplets(t.begin(), t.end());
        predictor_.compute(L);
        predictorOk_ = predictor_.info() == Eigen::Success;
    }
    void predict(Vertices& x, double target) {
        if (nf == 0) return;
        if (!predictorFactored_) factorPredictor(), predictorFactored_ = true;  // constant: once per Newton
        if (!predictorOk_) return;
        const Eigen::SimplicialLDLT<SpMat>& solver = predictor_;
        Vertices gV;
        const double V = closedVolumeGradient(x, pb.closed.F, gV, P.origin);
        Eigen::MatrixXd G(nf, 3);
        for (int I = 0; I < nf; ++I) G.row(I) = gV.row(P.freeVertices[size_t(I)]);
        const Eigen::MatrixXd U = solver.solve(G);
        if (!U.allFinite()) return;
        const double slope = (U.array() * G.array()).sum();
        if (!(slope > 0.0)) return;
        // V(x + s U) is a cubic in s: a few secant/Newton steps from the linear guess.
        double s = (target - V) / slope;
        Vertices y = x;
        for (int it = 0; it < 20; ++it) {
            y = x;
            for (int I = 0; I < nf; ++I) y.row(P.freeVertices[size_t(I)]) += s * U.row(I);
            Vertices gy;
            const double Vy = closedVolumeGradient(y, pb.closed.F, gy, P.origin);
            double dVds = 0.0;
            for (int I = 0; I < nf; ++I) dVds += gy.row(P.freeVertices[size_t(I)]).dot(U.row(I));
            const double c = Vy - target;
            if (std::abs(c) <= 1e-12 * P.volumeScale || !(std::abs(dVds) > 0.0)) break;
            s -= std::clamp(c / dVds, -std::abs(s) - 1.0, std::abs(s) + 1.0);
        }
        if (y.allFinite()) x = y;
    }

    enum class Outcome { Converged, Stalled, Infeasible, Cancelled, TimeLimit, IterationLimit };

    // The constrained step from the current factorisation alone (M = the factorised matrix):
    // dx = -Proj(r) - c/(g.bM) bM with bM = M^-1 g, Proj(v) = M^-1 v - (g.M^-1 v / g.bM) bM, so
    // that g.dx = -c. False when the factorisation gives no usable answer.
    bool directStep(const Eigen::VectorXd& r, const Eigen::VectorXd& g, double c, Eigen::VectorXd& dx) {
        // M^-1 [g r] in one solve: the triangular solves are memory-bound, a second column is ~free.
        rhs2_.resize(g.size(), 2);
        rhs2_.col(0) = g;
        rhs2_.col(1) = r;
        factor.solve(rhs2_, sol2_);
        bM = sol2_.col(0);
        gbM = g.dot(bM);
        if (!bM.allFinite() || !(std::abs(gbM) > 1e-300)) return false;
        projR_ = sol2_.col(1);
        projR_ -= (g.dot(projR_) / gbM) * bM;
        dx = -projR_ - (c / gbM) * bM;
        return dx.allFinite();
    }
    void project(const Eigen::VectorXd& v, Eigen::VectorXd& out) {
        factor.solve(v, out);
        out -= (g_dot(out) / gbM) * bM;
    }
    double g_dot(const Eigen::VectorXd& v) const { return gCur->dot(v); }

    // Projected preconditioned CG (Gould, Hribar & Nocedal 2001) on the exact Hessian (in H.M)
    // restricted to g.dx = -c, preconditioned by the current factorisation (of the PSD-projected
    // Hessian, or of an earlier iterate's), started from dx (which must satisfy g.dx = -c). Stops
    // when the preconditioned residual has dropped by eta; on negative curvature it keeps the
    // iterate reached (Steihaug). Converged: the exact Newton step to eta; Truncated: dx is a
    // usable descent step but not the Newton step; Failed: dx is unusable. Call right after
    // directStep(r, ...), whose Proj(r) it reuses.
    enum class Pcg { Converged, Truncated, Failed };
    Pcg pcgRefine(const Eigen::VectorXd& r, double eta, int maxIts, Eigen::VectorXd& dx, int& its) {
        its = 0;
        const auto Hs = H.M.selfadjointView<Eigen::Lower>();
        const double ref = r.dot(projR_);  // the preconditioned size of the Newton system at dx = 0 (directStep's)
        rho_ = Hs * dx + r;
        project(rho_, z_);
        double rz = rho_.dot(z_);
        if (!(ref > 0.0) || !std::isfinite(rz)) return Pcg::Failed;
        d_ = -z_;
        for (; its < maxIts; ++its) {
            if (rz <= eta * eta * ref) return Pcg::Converged;
            if (watch().cancelled()) return Pcg::Truncated;
            Hd_ = Hs * d_;
            const double dHd = d_.dot(Hd_);
            if (!(dHd > 0.0)) return Pcg::Truncated;  // H is not positive on the tangent space here
            const double alpha = rz / dHd;
            dx += alpha * d_;
            rho_ += alpha * Hd_;
            project(rho_, z_);
            const double rzNew = rho_.dot(z_);
            if (!std::isfinite(rzNew) || !dx.allFinite()) return Pcg::Failed;
            d_ = -z_ + (rzNew / rz) * d_;
            rz = rzNew;
        }
        return rz <= eta * eta * ref ? Pcg::Converged : Pcg::Truncated;
    }

    // Backtracking on E along dx, each trial pulled back onto V = target. True when a step was
    // accepted (xTry holds it).
    bool lineSearch(const Vertices& x, const Eigen::VectorXd& r, const Eigen::VectorXd& dx, const Vertices& fext,
                    double E, double target, Vertices& xTry) const {
        const double D = r.dot(dx);
        if (!(D < 0.0)) return false;  // not a descent direction on the constraint
        const double eScale = pb.stiffness * P.meanRest * P.meanRest * std::max(1, nf);
        // Clamp: no vertex moves by more than a quarter of the model's size in one step.
        double maxMove = 0.0;
        for (int I = 0; I < nf; ++I) maxMove = std::max(maxMove, dx.segment<3>(3 * I).norm());
        const double limit = 0.25 * (pb.closed.V.colwise().maxCoeff() - pb.closed.V.colwise().minCoeff()).norm();
        double alpha = maxMove > limit ? limit / maxMove : 1.0;
        for (int ls = 0; ls < 30; ++ls, alpha *= 0.5) {
            xTry = x;
            addFree(xTry, dx, alpha);
            if (!restore(xTry, target) || !xTry.allFinite()) continue;
            const double Et = energy(P, xTry, fext);
            if (Et <= E + 1e-4 * alpha * D || (alpha == 1.0 && Et - E <= 1e-13 * eScale)) return true;
            if (Et - E <= 1e-13 * eScale && alpha * maxMove < 1e-12 * P.meanRest) return false;
        }
        return false;
    }

    Outcome run(Vertices& x, double target, double tol, double volTol, int maxIter, double& lastResidual) {
        const double k = pb.stiffness;
        Vertices fext, gE, gV, xTry;
        Eigen::VectorXd r, g, dx;
        gCur = &g;
        bool haveFactor = carryFactor && factorValid;  // an earlier solve's factorisation, as a preconditioner
        reuseOk = haveFactor;
        int level = 0;  // 0 exact Hessian; >= 1 projected springs + mu = k * 10^(2 level - 10)
        double res0 = -1.0;
        for (int iter = 0; iter < maxIter; ++iter, ++totalIterations) {
            if (watch().cancelled()) return Outcome::Cancelled;
            if (watch().outOfTime()) return Outcome::TimeLimit;
            externalLoad(P, x, fext);
            const double E = energyAndGradient(P, x, fext, gE);
            const double V = closedVolumeGradient(x, pb.closed.F, gV, P.origin);
            toFree(gE, r);
            toFree(gV, g);
            const double gg = g.squaredNorm();
            if (!(gg > 0.0) || !std::isfinite(gg)) return Outcome::Stalled;  // |grad V| = 0: degenerate
            const double p = g.dot(r) / gg;
            r -= p * g;  // r = grad E - p grad V
            double fn = 0.0;
            for (int i : P.freeVertices) fn += fext.row(i).squaredNorm();
            const double res = r.norm() / (std::sqrt(fn) + k * P.meanRest * std::sqrt(double(std::max(1, nf))));
            const double c = V - target;
            lastResidual = res;
            if (!std::isfinite(res) || !std::isfinite(E)) return Outcome::Stalled;
            if (res0 < 0) res0 = res;
            energies.push_back(E);
            watch().progress({progressFraction(res0, res, tol), totalIterations, res, V});
            if (res <= tol && std::abs(c) <= volTol * P.volumeScale) return Outcome::Converged;
            if (maxStrain(P, x) > 10.0 * pb.maxStrain && iter > 3) return Outcome::Infeasible;

            bool accepted = false;
            const bool endgame = res < kEndgameResidual;
            const double endgameEta = std::min(kEndgameEta, std::sqrt(res));  // superlinear forcing
            // 1. The step from the last factorisation, refined by a few CG iterations on this
            // iterate's Hessian (projected early, exact in the endgame); the factorisation is
            // ~90 % of a direct iteration's cost and a CG iteration is one solve (~1/30 of it).
            if (haveFactor && reuseOk) {
                if (watch().cancelled()) return Outcome::Cancelled;
                Eigen::VectorXd step;
                int its = 0;
                Pcg st = Pcg::Failed;
                if (directStep(r, g, c, step)) {
                    assemble(x, p, !endgame, 0.0);
                    st = pcgRefine(r, endgame ? endgameEta : kEarlyEta, endgame ? kEndgameMaxIts : kEarlyMaxIts, step, its);
                    pcgIterations += its;
                    accepted = st == Pcg::Converged && lineSearch(x, r, step, fext, E, target, xTry);
                }
                if (!accepted) reuseOk = false;  // refactorise, and until then factorise every time
            }
            // 2. A fresh factorisation at x of the Hessian with the compressed springs' negative
            // transverse stiffness dropped (PSD): from a far start this projected Newton needs
            // fewer iterations than the exact one (measured: 6 vs 9 at 2437 vertices, 7 vs 11 at
            // 8587), whose steps wander through the non-convex region; in the endgame the exact
            // Newton step is recovered by CG on the exact Hessian. If the factorisation is
            // unusable: a growing diagonal shift.
            for (; !accepted && level <= 8; ++level) {
                if (watch().cancelled()) return Outcome::Cancelled;
                const double mu = level == 0 ? 0.0 : k * std::pow(10.0, 2.0 * level - 10.0);
                assemble(x, p, true, mu);
                haveFactor = factorValid = factor.factorize(H.M);
                ++factorisations;
                reuseOk = true;
                if (level > 0) ++shiftedFactorisations;
                if (!haveFactor || !directStep(r, g, c, dx)) continue;
                if (endgame && level == 0) {
                    Eigen::VectorXd refined = dx;
                    int its = 0;
                    assemble(x, p, false, 0.0);
                    const Pcg st = pcgRefine(r, endgameEta, kEndgameMaxIts, refined, its);
                    pcgIterations += its;
                    if (st != Pcg::Failed && lineSearch(x, r, refined, fext, E, target, xTry)) {
                        accepted = true;
                        break;
                    }
                }
                accepted = lineSearch(x, r, dx, fext, E, target, xTry);
                if (accepted) break;
            }
            if (!accepted) return Outcome::Stalled;
            x = xTry;
            level = std::max(0, level - 2);  // try a better model again next time
        }
        return Outcome::IterationLimit;
    }
    // Tuning, measured on the disc fixtures (bench_physics BM_Equilibrium): below this residual the
    // exact Newton step is recovered by CG (the projected Hessian alone converges only linearly
    // when springs stay compressed at the solution).
    static constexpr double kEndgameResidual = 1e-4;
    static constexpr double kEarlyEta = 0.3, kEndgameEta = 0.01;  // CG forcing terms
    static constexpr int kEarlyMaxIts = 5, kEndgameMaxIts = 10;   // CG iterations before refactorising
    Eigen::VectorXd bM;     // M^-1 g for the current factorisation M and constraint gradient g
    double gbM = 0.0;
    const Eigen::VectorXd* gCur = nullptr;
    Eigen::VectorXd projR_, z_, rho_, d_, Hd_;
    Eigen::MatrixXd rhs2_, sol2_;
    bool reuseOk = false;  // the current factorisation may precondition the next iterate's step
    int pcgIterations = 0;
    int shiftedFactorisations = 0;  // fallbacks with a diagonal shift (level >= 1)
    Eigen::SimplicialLDLT<SpMat> predictor_;  // the predictor's Laplacian, factorised once
    bool predictorFactored_ = false, predictorOk_ = false;

    bool factorValid = false;  // `factor` holds a successful numeric factorisation (of this or an earlier solve)
    bool carryFactor = false;  // this solve's first step may use an earlier solve's factorisation

    // A new solve on this structure: its watch, and counters from zero. carry = false: the
    // numeric factorisation of an earlier solve is not used (run() factorises first), so the
    // solve's arithmetic is the same whether this Newton is new or not. carry = true: the first
    // step is the earlier factorisation's, refined by CG on this iterate's Hessian (the path
    // run() takes between its own iterates), and a fresh one only if that step is refused.
    void begin(Watch& w, bool carry) {
        watch_ = &w;
        totalIterations = factorisations = pcgIterations = shiftedFactorisations = 0;
        energies.clear();
        reuseOk = false;
        carryFactor = carry;
    }
};

// One solve of P's problem (at P's target volume) with a Newton built on P's structure.
SolveResult solvePrepared(const PreparedProblem& P, Newton& newton, const SolveOptions& o, bool carryFactor) {
    const InjectionProblem& pb = *P.problem;
    Watch watch(o);
    SolveResult res;
    newton.begin(watch, carryFactor);
    Vertices x = pb.closed.V;
    if (o.initialPositions && o.initialPositions->rows() == x.rows() && o.initialPositions->cols() == 3 &&
        o.initialPositions->allFinite()) {
        x = *o.initialPositions;
        for (int i : pb.fixed) x.row(i) = pb.closed.V.row(i);
    }
    double lastRes = 0.0;
    using O = Newton::Outcome;
    O out = O::Converged;
    if (!newton.nf) {
        out = O::Converged;
    } else {
        newton.predict(x, pb.targetVolume);
        if (!newton.restore(x, pb.targetVolume)) {
            x = pb.closed.V;
            out = O::Stalled;
        } else {
            out = newton.run(x, pb.targetVolume, o.tolerance, o.volumeTolerance, o.maxIterations, lastRes);
        }
        if (out == O::Stalled) {
            // A big volume change from the rest state: ramp the target in load steps.
            x = pb.closed.V;
            newton.energies.clear();
            const int steps = 4;
            for (int j = 1; j <= steps && (out = O::Converged, true); ++j) {
                const double t = P.V0 + P.dV * j / steps;
                newton.predict(x, t);
                if (!newton.restore(x, t)) {
                    out = O::Stalled;
                    break;
                }
                out = newton.run(x, t, j == steps ? o.tolerance : std::max(o.tolerance, 1e-4),
                                 j == steps ? o.volumeTolerance : 1e-3, o.maxIterations, lastRes);
                if (out != O::Converged) break;
            }
        }
    }
    res.x = x;
    res.iterations = newton.totalIterations;
    res.energyHistory = newton.energies;
    const Residual r = staticResidual(P, x);
    res.residual = r.value;
    res.volume = r.volume;
    res.pressure = r.pressure;
    res.maxStrain = maxStrain(P, x);
    switch (out) {
        case O::Converged:
            res.status = res.maxStrain > pb.maxStrain ? SolveStatus::Infeasible : SolveStatus::Converged;
            break;
        case O::Infeasible: res.status = SolveStatus::Infeasible; break;
        case O::Cancelled: res.status = SolveStatus::Cancelled, res.message = "Cancelled."; break;
        case O::TimeLimit:
            res.status = SolveStatus::TimeLimit;
            res.message = "The time budget ran out before the solver converged.";
            break;
        case O::IterationLimit:
            res.status = SolveStatus::IterationLimit;
            res.message = "The iteration limit was reached before the solver converged.";
            break;
        case O::Stalled:
            res.status = res.maxStrain > pb.maxStrain ? SolveStatus::Infeasible : SolveStatus::Diverged;
            res.message = "The equilibrium solver could not make progress (degenerate or inverted geometry?).";
            break;
    }
    if (res.status == SolveStatus::Infeasible) res.message = infeasibleMessage(P, res.maxStrain);
    if ((out == O::TimeLimit || out == O::IterationLimit) && res.maxStrain > pb.maxStrain) {
        res.status = SolveStatus::Infeasible;
        res.message = infeasibleMessage(P, res.maxStrain);
    }
    res.seconds = watch.seconds();
    watch.finalProgress({1.0, res.iterations, res.residual, res.volume});
    return res;
}

}  // namespace equilibrium

using equilibrium::Newton;
using equilibrium::solvePrepared;

SolveResult solveEquilibrium(const InjectionProblem& pb, const SolveOptions& o) {
    const PreparedProblem P = prepare(pb);
    Newton newton(P, o.supernodal);
    return solvePrepared(P, newton, o, false);
}

struct EquilibriumStructure::Impl {
    InjectionProblem problem;  // owned: P points into it
    PreparedProblem P;
    std::unique_ptr<Newton> newton;  // built on P
};

EquilibriumStructure::EquilibriumStructure(InjectionProblem problem, bool supernodal) : impl_(std::make_unique<Impl>()) {
    impl_->problem = std::move(problem);
    impl_->P = prepare(impl_->problem);
    impl_->newton = std::make_unique<Newton>(impl_->P, supernodal);
}

EquilibriumStructure::~EquilibriumStructure() = default;

const InjectionProblem& EquilibriumStructure::problem() const { return impl_->problem; }

SolveResult EquilibriumStructure::solve(double targetVolume, const SolveOptions& o, bool carryFactor) {
    impl_->problem.targetVolume = targetVolume;
    setTargetVolume(impl_->P, targetVolume);
    return solvePrepared(impl_->P, *impl_->newton, o, carryFactor);
}

}  // namespace planner::physics::detail

#pragma once
// Internal to the physics library: an InjectionProblem validated and turned into what all three
// solvers share (springs, free/fixed numbering, loads, the static residual).
#include <array>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "planner/physics/bending.h"
#include "planner/physics/injection.h"

namespace planner::physics::detail {

struct PreparedProblem {
    const InjectionProblem* problem = nullptr;
    std::vector<std::array<int, 2>> edges;
    Eigen::VectorXd rest;           // per edge
    Eigen::VectorXd k;              // per edge, N/m: stiffness x the spring's weight
    std::vector<int> freeIndex;     // vertex -> free number, -1 = fixed
    std::vector<int> freeVertices;  // free number -> vertex
    Vertices gravityLoad;           // #V x 3, m_i g (zero rows for fixed vertices)
    Vec3 origin;                    // volume origin (centroid at rest)
    double meanRest = 0.0;
    double V0 = 0.0;                // volume at rest
    double dV = 0.0;                // target - V0
    double volumeScale = 0.0;       // max(|dV|, tiny): denominator of the volume error
    bool hydrostatic = false;       // some hydrostatic load (column or potential)
    bool potential = false;         // ... and it is the potential E_h (equilibrium only)
    std::vector<BendingHinge> hinges;  // empty = no bending
    std::vector<int> deepVertices;     // free vertices on the deep layer
    Eigen::VectorXd deepWeight;        // per deepVertices: kappa A_i, N/m
};

// The deep layer's one-sided C2 penalty phi (see InjectionProblem) and its derivatives.
struct DeepPenalty {
    double value = 0.0, slope = 0.0, curvature = 0.0;
};
DeepPenalty deepPenalty(double s, double eps);

// Empty string when the problem is well-formed; otherwise a readable reason.
std::string validate(const InjectionProblem& problem);
PreparedProblem prepare(const InjectionProblem& problem);  // throws std::invalid_argument
// What of P depends on the target volume (dV, volumeScale), set as prepare sets it; the problem's
// own targetVolume is the caller's to set.
void setTargetVolume(PreparedProblem& P, double targetVolume);

// gravity + hydrostatic load at x (#V x 3), zero rows for fixed vertices.
void externalLoad(const PreparedProblem& P, const Vertices& x, Vertices& fext);
// E(x) = sum k_e/2 (l - L)^2 - fext.(x - X0); grad (out) #V x 3 (rows of fixed vertices included).
double energyAndGradient(const PreparedProblem& P, const Vertices& x, const Vertices& fext, Vertices& grad);
double energy(const PreparedProblem& P, const Vertices& x, const Vertices& fext);
// The terms beyond springs and the lagged load: E_h (potential), bending, deep layer. grad
// (optional) is ADDED to.
double smoothTerms(const PreparedProblem& P, const Vertices& x, Vertices* grad);

struct Residual {
    double value = 0.0;     // normalised, see injectionResidual
    double pressure = 0.0;  // least-squares multiplier
    double volume = 0.0;
    double volumeError = 0.0;  // |V - Vt| / volumeScale
};
Residual staticResidual(const PreparedProblem& P, const Vertices& x);
double maxStrain(const PreparedProblem& P, const Vertices& x);

// Cancel / time / progress bookkeeping shared by the solvers.
class Watch {
public:
    explicit Watch(const SolveOptions& o) : o_(o), start_(std::chrono::steady_clock::now()), lastProgress_(start_) {}
    double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
    bool cancelled() const { return o_.cancel && o_.cancel->load(std::memory_order_relaxed); }
    bool outOfTime() const { return seconds() > o_.timeBudgetSeconds; }
    void progress(const SolveProgress& p) {
        if (!o_.onProgress) return;
        const auto now = std::chrono::steady_clock::now();
        if (std::chrono::duration<double>(now - lastProgress_).count() < 0.05) return;
        lastProgress_ = now;
        o_.onProgress(p);
    }
    void finalProgress(const SolveProgress& p) const {
        if (o_.onProgress) o_.onProgress(p);
    }

private:
    const SolveOptions& o_;
    std::chrono::steady_clock::time_point start_, lastProgress_;
};

// Fraction done from the residual's progress on a log scale.
double progressFraction(double residual0, double residual, double tolerance);

std::string infeasibleMessage(const PreparedProblem& P, double strain);

// The last line of the never-NaN promise: a solve that ended on a non-finite position gives back
// `rest` (#V x 3, the closed region's positions before the run) with status Diverged.
void keepFinite(SolveResult& r, const Vertices& rest);

SolveResult solvePbd(const InjectionProblem& problem, bool xpbd, const SolveOptions& options);
SolveResult solveEquilibrium(const InjectionProblem& problem, const SolveOptions& options);

// The equilibrium solver's state that depends on the problem's structure only (its preparation,
// the Hessian's pattern, the symbolic factorisation, the predictor's factor), kept for solves of
// the same problem at other target volumes: solve(t, o, false) gives what solveEquilibrium gives
// for the problem with targetVolume t (bit for bit: the solve factorises afresh); carryFactor =
// true lets its first step use the last solve's numeric factorisation (see Newton::begin).
// Not thread-safe: one solve at a time.
class EquilibriumStructure {
public:
    EquilibriumStructure(InjectionProblem problem, bool supernodal);  // throws std::invalid_argument
    ~EquilibriumStructure();
    EquilibriumStructure(const EquilibriumStructure&) = delete;
    EquilibriumStructure& operator=(const EquilibriumStructure&) = delete;
    SolveResult solve(double targetVolume, const SolveOptions& options, bool carryFactor);
    const InjectionProblem& problem() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace planner::physics::detail

#pragma once
// The fat-grafting problem in physical terms, and the one call that solves it. This is the
// boundary between the physics library and the module: everything here is SI (m, kg, s).
#include <array>
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::physics {

// How the weight of the injected fluid loads the walls.
enum class HydrostaticModel {
    Column,    // the source system's: rho |g| h_i A_i along g, h_i a ray-cast column height, re-evaluated
               // at every iterate (lagged, not differentiated; 0.8-1.46 x the fluid's weight)
    Potential  // E_h = rho |g| int_V height dV (hydrostatic.h): exact pressure, exact weight, a Hessian
};

// The energy that is minimised (and that region.json states explicitly):
//   E(x) = sum_edges k w_ij/2 (|x_i - x_j| - L_ij)^2  - sum_i m_i g.x_i  - (hydrostatic work | + E_h(x))
//          + D/2 sum_hinges w_e |sum_j K_ej (x_j - X_j)|^2             (bending, bending.h)
//          + sum_i kappa A_i phi(-n_i.(x_i - X_i) - d)                 (deep layer, one-sided)
//   subject to  V(x) = targetVolume,  x_i = X_i for fixed i.
// closed.V may hold vertices that no triangle of closed.F uses (e.g. the ring of unmoved skin
// outside the region that clamps the bending hinges): they must be fixed; their mass may be 0.
// The PBD solvers always use the column load and ignore the deep layer (their residual is
// measured on that model): pbd-thesis solves the source system's model (springs, gravity, the
// column load, the volume; no bending), xpbd adds the bending as one constraint per hinge
// (bending_constraint.h, compliance 1/bendingStiffness).
struct InjectionProblem {
    TriMesh closed;                   // closed, outward-oriented, metres (#V x 3, #F x 3)
    std::vector<int> fixed;           // vertex indices that never move
    Eigen::VectorXd masses;           // #V, kg, summing to the tissue mass
    std::vector<std::array<int, 2>> edges;  // springs; empty = every edge of `closed`
    Eigen::VectorXd restLengths;      // per edge, m; empty = lengths in `closed`
    double stiffness = 50.0;          // k, N/m (XPBD compliance = 1/(k w))
    // w per edge, dimensionless, > 0 (e.g. membraneSpringWeights: the same membrane on any
    // triangulation); empty = 1 for every spring. PbdThesis ignores it (the source system's springs).
    Eigen::VectorXd springWeights;
    Vec3 gravity = Vec3(0, -9.81, 0); // m/s^2; zero vector = no gravity
    double density = 0.0;             // kg/m^3 of the injected fluid; 0 = no hydrostatic pressure
    double targetVolume = 0.0;        // m^3 = V0 + dV
    double maxStrain = 1.0;           // largest edge strain (l - L)/L a solution may need; beyond: Infeasible
    HydrostaticModel hydrostaticModel = HydrostaticModel::Column;  // equilibrium only (PBD: always Column)
    // Bending (equilibrium only): the triangles over which the skin bends (#B x 3, rows indexing
    // closed.V; hinges = their interior edges, weights at rest); empty or D = 0: a pure membrane.
    Triangles bendingTriangles;
    double bendingStiffness = 0.0;    // D, N m (plate: E t^3 / (12 (1 - nu^2)))
    // Deep layer (equilibrium only): a one-sided elastic foundation under the skin. Vertex i with a
    // non-zero row n_i (unit rest outward normal) pays kappa A_i phi(s), s = -n_i.(x_i - X_i) - d
    // (how far it went in beyond the allowance d), A_i its dual area in closed.F at rest, phi a C2
    // one-sided quadratic: 0 for s <= 0, s^3 / (6 eps) up to eps, then s^2/2 - eps s/2 + eps^2/6.
    Vertices deepLayerNormals;        // #V x 3 or empty (= no deep layer)
    double deepLayerAllowance = 0.0;  // d, m: how far inward a vertex may move freely
    double deepLayerStiffness = 1e9;  // kappa, N/m^3 (Pa per m of penetration)
    double deepLayerSmoothing = 2e-5; // eps, m
};

enum class SolverKind {
    PbdThesis,   // the source system: plain PBD, stiffness as a [0,1] factor, its stop rule
    Xpbd,        // XPBD with compliance, residual stop
    Equilibrium  // Newton on the quasi-static equilibrium, volume by a Lagrange multiplier
};

enum class SolveStatus { Converged, IterationLimit, TimeLimit, Cancelled, Infeasible, Diverged, InvalidInput };

struct SolveProgress {
    double fraction = 0.0;  // 0..1, an estimate
    int iteration = 0;
    double residual = 0.0;  // normalised
    double volume = 0.0;    // m^3
};

struct SolveOptions {
    double tolerance = 1e-8;          // normalised residual to stop at
    int maxIterations = 100000;
    double timeBudgetSeconds = 30.0;
    const std::atomic<bool>* cancel = nullptr;             // polled at least every few ms
    std::function<void(const SolveProgress&)> onProgress;  // called from the solving thread
    int threads = 1;                  // accepted, unused: every solver is single-threaded (deterministic)
    double volumeTolerance = 1e-6;    // |V - Vt| / max(|dV|, tiny) to stop at (all solvers)
    // Equilibrium only: factorise with CHOLMOD's supernodal Cholesky when the build has it
    // (PLANNER_HAVE_CHOLMOD); false, or a build without it: Eigen's SimplicialLDLT. Same answer.
    bool supernodal = true;
    // Equilibrium only: a warm start. Newton begins at these positions (#V x 3, m: e.g. the last
    // solve of the same problem at a nearby target volume) instead of the rest shape; null, a
    // wrong shape or a non-finite value: the rest shape. Fixed vertices are put back at rest. A
    // stalled warm start falls back to the ramp from rest, so the answer is the cold solve's.
    const Vertices* initialPositions = nullptr;
    // PBD / XPBD only:
    double timeStep = 0.0;            // s, fixed; 0 = automatic: 0.5 sqrt(mean mass / k), the time scale of
                                      // one spring. XPBD's fixed point is biased by O(dt^2) (unconverged
                                      // inner sweeps), so a quasi-static solve wants dt near that scale
    int iterationsPerStep = 4;        // constraint sweeps per step
    double damping = 0.05;            // [0,1], applied in the last velocity update
    int stabilisationPasses = 10;     // constraint-only projections before the run
    double pbdStiffness = 1.0;        // PbdThesis: per-iteration stiffness factor of the springs, [0,1]
    double pbdStopThreshold = 1e-6;   // PbdThesis: stop when sum_i |x_i(n) - x_i(n-1)|_1 < this (m)
};

struct SolveResult {
    Vertices x;                    // #V x 3, metres
    SolveStatus status = SolveStatus::InvalidInput;
    std::string message;           // readable, for the surgeon, when status is not Converged
    int iterations = 0;
    double seconds = 0.0;
    double residual = 0.0;         // normalised static residual at x
    double volume = 0.0;           // m^3 at x
    double pressure = 0.0;         // Pa: the volume constraint's multiplier (internal pressure)
    double maxStrain = 0.0;        // largest edge strain (l - L)/L at x
    // Equilibrium: the energy after every accepted Newton iteration (hydrostatic load frozen at that
    // iteration's start), for inspection and tests; empty for the other solvers.
    std::vector<double> energyHistory;
};

PLANNER_API const char* solverName(SolverKind kind);            // "pbd-thesis" | "xpbd" | "equilibrium"
PLANNER_API bool parseSolverKind(const std::string& name, SolverKind& out);
PLANNER_API const char* statusName(SolveStatus status);         // "converged", "infeasible", ...

// Normalised static residual (the stopping rule of every solver), at positions x (#V x 3):
//   r_i = grad_i E(x) - p grad_i V(x) over the free vertices, p the least-squares multiplier;
//   residual = |r| / (|f_ext| + k * Lmean * sqrt(#free))
// with f_ext the gravity plus hydrostatic load on the free vertices and Lmean the mean rest length:
// dimensionless, ~1 for a force error of a spring stretched by 100 %, independent of N and units.
// pressure (out) = p. Returns the residual; throws std::invalid_argument on a malformed problem.
PLANNER_API double injectionResidual(const InjectionProblem& problem, const Vertices& x, double& pressure);

// Solves on the calling thread. Never returns NaN: a failure is a status with a message.
PLANNER_API SolveResult solveInjection(const InjectionProblem& problem, SolverKind kind, const SolveOptions& options);

}  // namespace planner::physics

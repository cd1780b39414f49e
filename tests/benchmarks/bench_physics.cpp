// Physics timings (the "done when" numbers). Disc fixtures: rings 28 -> 2437 patch vertices
// (the thesis's 2375-vertex region), rings 53 -> 8587 (its 8417-vertex subdivision).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "planner/physics/equilibrium_session.h"
#include "planner/physics/injection.h"
#include "planner/physics/membrane_spring_weights.h"
#include "planner/physics/mesh_edges.h"
#include "planner/physics/particle_system.h"
#include "planner/physics/scenarios.h"
#include "planner/physics/test_shapes.h"

using namespace planner;
using namespace planner::physics;

namespace {

InjectionProblem disc(int rings) {
    DiscProblemOptions d;
    d.rings = rings;
    d.injectedVolume = 2e-6;
    return makeDiscProblem(d);
}

ParticleSystem xpbdSystem(const InjectionProblem& p, int iterationsPerStep) {
    ParticleMesh m;
    m.x = p.closed.V;
    m.F = p.closed.F;
    m.invMass = p.masses.cwiseInverse();
    for (int f : p.fixed) m.invMass(f) = 0.0;
    m.edgeCompliance = 1.0 / p.stiffness;
    m.closed = true;
    m.targetVolume = p.targetVolume;
    m.collidesWithParticles = m.collidesWithPlanes = false;
    StepSettings s;
    s.model = ConstraintModel::Xpbd;
    s.iterations = iterationsPerStep;
    s.dt = 1e-3;
    s.gravity = p.gravity;
    ParticleSystem sys(s);
    sys.addMesh(std::move(m));
    return sys;
}

// One XPBD iteration = one sweep over every spring and the volume constraint, within steps of 10.
void BM_XpbdIteration(benchmark::State& state) {
    const InjectionProblem p = disc(int(state.range(0)));
    ParticleSystem sys = xpbdSystem(p, 10);
    for (auto _ : state) sys.step();
    state.counters["vertices"] = double(p.closed.V.rows());
    // Time per step / 10 = time per iteration (read the CPU column).
    state.counters["iterations_per_second"] = benchmark::Counter(10.0 * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_XpbdIteration)->Arg(28)->Arg(53)->Unit(benchmark::kMillisecond);

// Equilibrium to the accuracy (RMS error <= 1e-3 of the max displacement, volume error
// <= 1e-3 of dV) against a reference solved to round-off; counters report the achieved errors.
// `weighted`: the springs carry the membrane's weights (membrane_spring_weights.h).
void equilibriumToAccuracy(benchmark::State& state, bool supernodal, bool weighted) {
    InjectionProblem p = disc(int(state.range(0)));
    if (weighted) p.springWeights = membraneSpringWeights(p.closed.V, p.closed.F, uniqueEdges(p.closed.F));
    SolveOptions ref;
    ref.tolerance = 1e-12;
    const SolveResult reference = solveInjection(p, SolverKind::Equilibrium, ref);
    SolveOptions o;
    o.tolerance = 1e-4;  // measured: gives RMS error ~3e-4 (2437) / ~5e-4 (8587) of the max displacement
    o.volumeTolerance = 1e-3;
    o.supernodal = supernodal;
    SolveResult r;
    for (auto _ : state) r = solveInjection(p, SolverKind::Equilibrium, o);
    const double maxDisp = (reference.x - p.closed.V).rowwise().norm().maxCoeff();
    state.counters["vertices"] = double(p.closed.V.rows());
    state.counters["newton_iterations"] = r.iterations;
    state.counters["rms_error_rel"] = std::sqrt((r.x - reference.x).rowwise().squaredNorm().mean()) / maxDisp;
    state.counters["volume_error_rel"] = std::abs(r.volume - p.targetVolume) / 2e-6;
    state.counters["converged"] = r.status == SolveStatus::Converged;
}

void BM_Equilibrium(benchmark::State& state) { equilibriumToAccuracy(state, state.range(1) != 0, false); }
BENCHMARK(BM_Equilibrium)->ArgsProduct({{28, 53}, {0, 1}})->ArgNames({"rings", "supernodal"})->Unit(benchmark::kMillisecond);

// One frame of the desktop's live preview (issue 14): the volume slider moves in steps of 1/32 of
// the disc's 2 cm³ (back and forth), each frame warm-started from the last with the preview's stop
// (tolerance 1e-5, at most 3 Newton steps). mode 0: solveInjection per frame (everything set up
// again, as the preview did before the session); 1: an EquilibriumSession (structure kept, a
// numeric factorisation per frame; the same answer bit for bit); 2: the session reusing the last
// frame's factorisation (FactorReuse::LastSolve, the preview's default).
void BM_PreviewFrame(benchmark::State& state) {
    InjectionProblem p = disc(int(state.range(0)));
    const int mode = int(state.range(1));
    SolveOptions o;
    o.tolerance = 1e-5;
    o.maxIterations = 3;
    const double target = p.targetVolume, step = 2e-6 / 32;
    Vertices warm = solveInjection(p, SolverKind::Equilibrium, SolveOptions{}).x;
    EquilibriumSession session(p);
    SolveResult r;
    long frame = 0, its = 0;
    for (auto _ : state) {
        const long k = frame++ % 8;
        p.targetVolume = target + step * double(k < 4 ? k : 8 - k);
        o.initialPositions = &warm;
        r = mode == 0 ? solveInjection(p, SolverKind::Equilibrium, o)
                      : session.solve(p.targetVolume, o, mode == 2 ? FactorReuse::LastSolve : FactorReuse::None);
        warm = r.x;
        its += r.iterations;
    }
    state.counters["vertices"] = double(p.closed.V.rows());
    state.counters["newton_iterations"] = double(its) / double(std::max(1L, frame));
    state.counters["residual"] = r.residual;
}
BENCHMARK(BM_PreviewFrame)->ArgsProduct({{28, 53}, {0, 1, 2}})->ArgNames({"rings", "mode"})->Unit(benchmark::kMillisecond);

// The membrane's spring weights: their cost once per run, and the weighted disc's equilibrium
// against the uniform one's (BM_Equilibrium/supernodal:1) at the same accuracy target.
void BM_MembraneSpringWeights(benchmark::State& state) {
    const InjectionProblem p = disc(int(state.range(0)));
    const auto edges = uniqueEdges(p.closed.F);
    for (auto _ : state) benchmark::DoNotOptimize(membraneSpringWeights(p.closed.V, p.closed.F, edges));
    state.counters["vertices"] = double(p.closed.V.rows());
}
BENCHMARK(BM_MembraneSpringWeights)->Arg(28)->Arg(53)->Unit(benchmark::kMillisecond);

void BM_EquilibriumWeighted(benchmark::State& state) { equilibriumToAccuracy(state, true, true); }
BENCHMARK(BM_EquilibriumWeighted)->Arg(28)->Arg(53)->Unit(benchmark::kMillisecond);

void BM_XpbdToTolerance(benchmark::State& state) {
    const InjectionProblem p = disc(int(state.range(0)));
    SolveOptions o;
    o.tolerance = 1e-4;
    o.maxIterations = 1000000;
    SolveResult r;
    for (auto _ : state) r = solveInjection(p, SolverKind::Xpbd, o);
    state.counters["steps"] = r.iterations;
    state.counters["residual"] = r.residual;
}
BENCHMARK(BM_XpbdToTolerance)->Arg(13)->Arg(28)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_PbdThesis(benchmark::State& state) {
    const InjectionProblem p = disc(int(state.range(0)));
    SolveResult r;
    for (auto _ : state) r = solveInjection(p, SolverKind::PbdThesis, {});
    state.counters["steps"] = r.iterations;
    state.counters["residual"] = r.residual;
}
BENCHMARK(BM_PbdThesis)->Arg(28)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_ScenarioStep(benchmark::State& state) {
    const auto kind = static_cast<ScenarioKind>(state.range(0));
    auto sc = makeScenario(kind);
    for (auto _ : state) sc->step();
    state.SetLabel(scenarioName(kind));
    state.counters["steps_per_second"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ScenarioStep)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

// PbdThesis and Xpbd: the injection problem as a ParticleSystem scene, stepped to a stop rule.
#include <algorithm>
#include <cmath>

#include "injection_prepared.h"
#include "planner/physics/constraints.h"
#include "planner/physics/particle_system.h"

namespace planner::physics::detail {

namespace {

InjectionProblem pbdModelProblem(const InjectionProblem& full, bool xpbd) {
    // The source system's model (PbdThesis): uniform springs, no bending, no deep layer, the column
    // load (see injection.h). XPBD keeps the skin's bending (a constraint per hinge, compliance 1/D)
    // and the springs' weights, so its equilibrium is the equilibrium solver's for the same energy
    // with the column load and without the deep layer.
    InjectionProblem pb = full;
    pb.hydrostaticModel = HydrostaticModel::Column;
    if (!xpbd) pb.bendingTriangles.resize(0, 3);
    if (!xpbd) pb.springWeights.resize(0);
    pb.deepLayerNormals.resize(0, 3);
    return pb;
}

// The closed region as one ParticleSystem mesh: P.freeVertices move (inverse mass 1/m), the rest
// are fixed; x #V x 3 and F #F x 3 are pb.closed's, the edges and rest lengths P's.
ParticleMesh pbdParticleMesh(const InjectionProblem& pb, const PreparedProblem& P, const SolveOptions& o) {
    ParticleMesh m;
    m.x = pb.closed.V;
    m.F = pb.closed.F;
    m.edges = P.edges;
    m.restLength = P.rest;
    m.invMass = Eigen::VectorXd::Zero(m.x.rows());
    for (int i : P.freeVertices) m.invMass(i) = 1.0 / pb.masses(i);
    m.edgeStiffness = std::clamp(o.pbdStiffness, 0.0, 1.0);
    m.edgeCompliance = 1.0 / pb.stiffness;
    if (pb.springWeights.size()) m.edgeComplianceScale = pb.springWeights.cwiseInverse();
    m.closed = true;
    m.targetVolume = pb.targetVolume;
    m.volumeCompliance = 0.0;  // hard: the injected volume is what the surgeon asked for
    m.fluidDensity = pb.density;
    m.collidesWithParticles = false;
    m.collidesWithPlanes = false;
    if (pb.bendingStiffness > 0.0) {
        m.hinges = P.hinges;
        m.bendingRest = pb.closed.V;
        m.bendingCompliance = 1.0 / pb.bendingStiffness;
    }
    return m;
}

// The time step from the mean free mass and the spring stiffness (half the mass-spring period's
// stability bound) unless the options give one.
StepSettings pbdStepSettings(const InjectionProblem& pb, const PreparedProblem& P, bool xpbd, const SolveOptions& o) {
    StepSettings s;
    double meanMass = 0.0;
    for (int i : P.freeVertices) meanMass += pb.masses(i);
    meanMass /= double(std::max<size_t>(1, P.freeVertices.size()));
    s.dt = o.timeStep > 0.0 ? o.timeStep : 0.5 * std::sqrt(meanMass / pb.stiffness);
    s.iterations = std::max(1, o.iterationsPerStep);
    s.damping = std::clamp(o.damping, 0.0, 1.0);
    s.gravity = pb.gravity;
    s.model = xpbd ? ConstraintModel::Xpbd : ConstraintModel::Pbd;
    s.maxCorrection = 5.0 * P.meanRest;  // one constraint never throws a particle further than a few edges
    return s;
}

// A few volume-only projections of x (#V x 3, in place) with inverse masses w (#V): the fixed
// vertices (w = 0) stay bitwise where they are.
void polishPbdVolume(const InjectionProblem& pb, const PreparedProblem& P, const Eigen::VectorXd& w, Vertices& x) {
    Vertices grad;
    for (int k = 0; k < 4; ++k) {
        const double C = volumeConstraint(x, pb.closed.F, pb.targetVolume, grad, P.origin);
        double dl;
        if (!volumeDeltaLambda(C, grad, w, 0.0, 0.0, 1.0, dl)) break;
        for (int i : P.freeVertices) x.row(i) += (w(i) * dl) * grad.row(i);
    }
}

}  // namespace

SolveResult solvePbd(const InjectionProblem& full, bool xpbd, const SolveOptions& o) {
    const InjectionProblem pb = pbdModelProblem(full, xpbd);
    const PreparedProblem P = prepare(pb);
    Watch watch(o);
    SolveResult res;
    res.status = SolveStatus::IterationLimit;

    ParticleSystem sys(pbdStepSettings(pb, P, xpbd, o));
    sys.addMesh(pbdParticleMesh(pb, P, o));
    sys.stabilise(std::max(0, o.stabilisationPasses));

    const int checkEvery = 4;
    const double hardStrain = 10.0 * pb.maxStrain;
    Residual r0 = staticResidual(P, sys.mesh(0).x), r = r0;
    int step = 0;
    for (; step < o.maxIterations; ++step) {
        if (watch.cancelled()) {
            res.status = SolveStatus::Cancelled;
            res.message = "Cancelled.";
            break;
        }
        if (watch.outOfTime()) {
            res.status = SolveStatus::TimeLimit;
            res.message = "The time budget ran out before the solver converged.";
            break;
        }
        const StepStats st = sys.step();
        if (!st.finite) {
            res.status = SolveStatus::Diverged;
            res.message = "The simulation produced non-finite positions; try a smaller time step.";
            break;
        }
        if (!xpbd && st.positionChange < o.pbdStopThreshold) {  // the thesis's rule
            ++step;
            res.status = SolveStatus::Converged;
            break;
        }
        if (step % checkEvery == 0) {
            r = staticResidual(P, sys.mesh(0).x);
            const double strain = maxStrain(P, sys.mesh(0).x);
            // A run whose residual grew far beyond its start blew up (time step too large for the
            // springs): that is divergence, not a volume the tissue cannot take.
            if (!std::isfinite(r.value) || !std::isfinite(strain) || (strain > hardStrain && r.value > 10.0 * r0.value)) {
                res.status = SolveStatus::Diverged;
                res.message = "The PBD simulation diverged (the residual grew instead of falling); try a smaller "
                              "time step, more damping or the equilibrium solver.";
                break;
            }
            if (strain > hardStrain) {
                res.status = SolveStatus::Infeasible;
                res.message = infeasibleMessage(P, strain);
                break;
            }
            if (xpbd && r.value <= o.tolerance && r.volumeError <= o.volumeTolerance) {
                ++step;
                res.status = SolveStatus::Converged;
                break;
            }
            watch.progress({progressFraction(r0.value, r.value, o.tolerance), step, r.value, r.volume});
        }
    }
    res.x = sys.mesh(0).x;
    res.iterations = step;
    // The loop ends on a linearised volume projection; polish the hard volume target to round-off
    // (a few volume-only projections, the fixed vertices untouched) so every solver delivers it.
    if (res.status != SolveStatus::Cancelled && res.status != SolveStatus::Diverged) {
        polishPbdVolume(pb, P, sys.mesh(0).invMass, res.x);
        if (!res.x.allFinite()) res.x = sys.mesh(0).x;
    }
    r = staticResidual(P, res.x);
    res.residual = r.value;
    res.volume = r.volume;
    res.pressure = r.pressure;
    res.maxStrain = maxStrain(P, res.x);
    if (res.status == SolveStatus::Converged && res.maxStrain > pb.maxStrain) {
        res.status = SolveStatus::Infeasible;
        res.message = infeasibleMessage(P, res.maxStrain);
    }
    if (res.status == SolveStatus::IterationLimit)
        res.message = "The iteration limit was reached before the solver converged.";
    res.seconds = watch.seconds();
    watch.finalProgress({1.0, res.iterations, res.residual, res.volume});
    return res;
}

}  // namespace planner::physics::detail

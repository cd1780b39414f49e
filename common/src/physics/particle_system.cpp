#include "planner/physics/particle_system.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "planner/physics/bending_constraint.h"
#include "planner/physics/collisions.h"
#include "planner/physics/constraints.h"
#include "planner/physics/hydrostatic.h"
#include "planner/physics/mesh_edges.h"
#include "planner/physics/vertex_areas.h"

namespace planner::physics {

const char* passName(Pass pass) {
    switch (pass) {
        case Pass::ExternalForces: return "external-forces";
        case Pass::HydrostaticPressure: return "hydrostatic-pressure";
        case Pass::Predict: return "predict";
        case Pass::CollisionGrid: return "collision-grid";
        case Pass::ParticleParticle: return "particle-particle";
        case Pass::ParticleTriangle: return "particle-triangle";
        case Pass::Planes: return "planes";
        case Pass::Distance: return "distance";
        case Pass::Bending: return "bending";
        case Pass::Tethers: return "tethers";
        case Pass::Volume: return "volume";
        case Pass::UpdateVelocities: return "update-velocities";
    }
    return "?";
}

ParticleSystem::ParticleSystem(StepSettings settings) : settings_(settings) {}

int ParticleSystem::addMesh(ParticleMesh m) {
    const Eigen::Index n = m.x.rows();
    if (m.v.rows() == 0) m.v.setZero(n, 3);
    if (m.v.rows() != n) throw std::invalid_argument("ParticleMesh: velocities must have one row per particle");
    if (m.invMass.size() != n) throw std::invalid_argument("ParticleMesh: invMass must have one entry per particle");
    if (m.F.size() && (m.F.minCoeff() < 0 || m.F.maxCoeff() >= n))
        throw std::invalid_argument("ParticleMesh: a triangle refers to a particle that does not exist");
    if (m.edges.empty() && m.F.rows()) m.edges = uniqueEdges(m.F);
    for (const auto& e : m.edges)
        if (e[0] < 0 || e[1] < 0 || e[0] >= n || e[1] >= n)
            throw std::invalid_argument("ParticleMesh: an edge refers to a particle that does not exist");
    if (m.restLength.size() == 0) {
        m.restLength.resize(Eigen::Index(m.edges.size()));
        for (size_t e = 0; e < m.edges.size(); ++e)
            m.restLength(Eigen::Index(e)) = (m.x.row(m.edges[e][0]) - m.x.row(m.edges[e][1])).norm();
    }
    if (m.restLength.size() != Eigen::Index(m.edges.size()))
        throw std::invalid_argument("ParticleMesh: restLength must have one entry per edge");
    for (const auto& h : m.hinges)
        for (int v : h.v)
            if (v < 0 || v >= n) throw std::invalid_argument("ParticleMesh: a hinge refers to a particle that does not exist");
    if (!m.hinges.empty() && m.bendingRest.rows() == 0) m.bendingRest = m.x;
    if (!m.hinges.empty() && m.bendingRest.rows() != n)
        throw std::invalid_argument("ParticleMesh: bendingRest must have one row per particle");
    for (const auto& t : m.tethers)
        if (t.vertex < 0 || t.vertex >= n || t.anchor < 0 || t.anchor >= n || m.invMass(t.anchor) != 0.0 ||
            !(m.invMass(t.vertex) > 0.0) || !(t.maxLength >= 0.0))
            throw std::invalid_argument("ParticleMesh: a tether needs a free particle, a fixed anchor and a length >= 0");
    if (!m.x.allFinite() || !m.invMass.allFinite() || (m.invMass.array() < 0).any())
        throw std::invalid_argument("ParticleMesh: positions and inverse masses must be finite, masses >= 0");
    meshes_.push_back(std::move(m));
    const ParticleMesh& added = meshes_.back();
    predicted_.push_back(added.x);
    hydro_.emplace_back(Vertices::Zero(n, 3));
    lambdaEdges_.emplace_back(Eigen::VectorXd::Zero(Eigen::Index(added.edges.size())));
    areas_.push_back(vertexAreas(added.x, added.F));
    lambdaVolume_.push_back(0.0);
    lambdaBending_.emplace_back(Vertices::Zero(Eigen::Index(added.hinges.size()), 3));
    return int(meshes_.size()) - 1;
}

void ParticleSystem::setParticles(Particles p) {
    if (p.v.rows() == 0) p.v.setZero(p.x.rows(), 3);
    if (p.v.rows() != p.x.rows()) throw std::invalid_argument("Particles: velocities must match positions");
    if (!(p.radius > 0.0) || !(p.mass > 0.0)) throw std::invalid_argument("Particles: radius and mass must be > 0");
    particles_ = std::move(p);
}

void ParticleSystem::addPlane(const Plane& plane) {
    Plane p = plane;
    const double n = p.normal.norm();
    if (!(n > 0.0)) throw std::invalid_argument("Plane: the normal must be non-zero");
    p.normal /= n;
    p.offset /= n;
    planes_.push_back(p);
}

std::vector<Pass> ParticleSystem::pipeline() const {
    const bool haveParticles = particles_.x.rows() > 0;
    bool anyHydro = false, anyClosed = false, anyEdges = false, anyHinges = false, anyTethers = false,
         anyMeshPlanes = false, anyMeshCollider = false;
    for (const auto& m : meshes_) {
        anyHydro |= m.closed && m.fluidDensity != 0.0 && settings_.gravity.squaredNorm() > 0.0;
        anyClosed |= m.closed;
        anyEdges |= !m.edges.empty();
        anyHinges |= !m.hinges.empty();
        anyTethers |= !m.tethers.empty();
        anyMeshPlanes |= m.collidesWithPlanes;
        anyMeshCollider |= m.collidesWithParticles && m.F.rows() > 0;
    }
    std::vector<Pass> passes = {Pass::ExternalForces};
    if (anyHydro) passes.push_back(Pass::HydrostaticPressure);
    passes.push_back(Pass::Predict);
    if (haveParticles) passes.push_back(Pass::CollisionGrid);
    if (haveParticles && particles_.x.rows() > 1) passes.push_back(Pass::ParticleParticle);
    if (haveParticles && anyMeshCollider) passes.push_back(Pass::ParticleTriangle);
    if (!planes_.empty() && (haveParticles || anyMeshPlanes)) passes.push_back(Pass::Planes);
    if (anyEdges) passes.push_back(Pass::Distance);
    if (anyHinges) passes.push_back(Pass::Bending);
    if (anyTethers) passes.push_back(Pass::Tethers);
    if (anyClosed) passes.push_back(Pass::Volume);
    passes.push_back(Pass::UpdateVelocities);
    return passes;
}

void ParticleSystem::projectMeshConstraints(size_t mi, bool xpbd, double dt) {
    ParticleMesh& m = meshes_[mi];
    Vertices& p = predicted_[mi];
    const double maxC = settings_.maxCorrection;
    Vec3 d1, d2;
    if (!m.edges.empty()) {
        const double alphaTilde = m.edgeCompliance / (dt * dt);
        Eigen::VectorXd& lam = lambdaEdges_[mi];
        for (size_t e = 0; e < m.edges.size(); ++e) {
            const int i = m.edges[e][0], j = m.edges[e][1];
            const double wi = m.invMass(i), wj = m.invMass(j);
            if (wi + wj == 0.0) continue;
            const Vec3 pi = p.row(i), pj = p.row(j);
            if (!m.edgesResistCompression && (pi - pj).squaredNorm() < m.restLength(Eigen::Index(e)) * m.restLength(Eigen::Index(e)))
                continue;
            bool ok;
            if (xpbd) {
                double dl;
                const double a = m.edgeComplianceScale.size() ? alphaTilde * m.edgeComplianceScale(Eigen::Index(e)) : alphaTilde;
                ok = projectDistanceXpbd(pi, pj, wi, wj, m.restLength(Eigen::Index(e)), a, lam(Eigen::Index(e)), d1, d2, dl);
                if (ok) lam(Eigen::Index(e)) += dl;
            } else {
                ok = projectDistancePbd(pi, pj, wi, wj, m.restLength(Eigen::Index(e)), m.edgeStiffness, d1, d2);
            }
            if (!ok) continue;
            clampCorrection(d1, maxC);
            clampCorrection(d2, maxC);
            p.row(i) += d1.transpose();
            p.row(j) += d2.transpose();
        }
    }
    if (!m.hinges.empty()) {
        const double alphaTilde = m.bendingCompliance / (dt * dt);
        Vertices& lam = lambdaBending_[mi];
        std::array<Vec3, 4> x, X, dp;
        std::array<double, 4> w;
        for (size_t e = 0; e < m.hinges.size(); ++e) {
            const BendingHinge& h = m.hinges[e];
            for (size_t j = 0; j < 4; ++j) {
                x[j] = p.row(h.v[j]).transpose();
                X[j] = m.bendingRest.row(h.v[j]).transpose();
                w[j] = m.invMass(h.v[j]);
            }
            bool ok;
            if (xpbd) {
                Vec3 dl;
                ok = projectBendingXpbd(h, x, X, w, alphaTilde, lam.row(Eigen::Index(e)).transpose(), dp, dl);
                if (ok) lam.row(Eigen::Index(e)) += dl.transpose();
            } else {
                ok = projectBendingPbd(h, x, X, w, m.bendingStiffness, dp);
            }
            if (!ok) continue;
            for (size_t j = 0; j < 4; ++j) {
                clampCorrection(dp[j], maxC);
                p.row(h.v[j]) += dp[j].transpose();
            }
        }
    }
    // Tethers are hard and one-sided in either model: a projection that only ever shortens.
    for (const Tether& t : m.tethers) {
        if (!projectTether(p.row(t.vertex).transpose(), m.x.row(t.anchor).transpose(), t.maxLength, d1)) continue;
        clampCorrection(d1, maxC);
        p.row(t.vertex) += d1.transpose();
    }
    if (m.closed) {
        const Vec3 origin = m.x.row(0);
        const double C = volumeConstraint(p, m.F, m.targetVolume, gradScratch_, origin);
        double dl;
        const double alphaTilde = xpbd ? m.volumeCompliance / (dt * dt) : 0.0;
        if (volumeDeltaLambda(C, gradScratch_, m.invMass, alphaTilde, xpbd ? lambdaVolume_[mi] : 0.0,
                              xpbd ? 1.0 : m.volumeStiffness, dl)) {
            lambdaVolume_[mi] += dl;
            for (Eigen::Index i = 0; i < p.rows(); ++i) {
                if (m.invMass(i) == 0.0) continue;
                Vec3 d = (m.invMass(i) * dl) * gradScratch_.row(i).transpose();
                clampCorrection(d, maxC);
                p.row(i) += d.transpose();
            }
        }
    }
}

void ParticleSystem::stabilise(int passes) {
    for (size_t m = 0; m < meshes_.size(); ++m) predicted_[m] = meshes_[m].x;
    for (int k = 0; k < passes; ++k) {
        for (size_t m = 0; m < meshes_.size(); ++m) {
            std::fill(lambdaEdges_[m].data(), lambdaEdges_[m].data() + lambdaEdges_[m].size(), 0.0);
            lambdaBending_[m].setZero();
            lambdaVolume_[m] = 0.0;
            projectMeshConstraints(m, false, settings_.dt);
        }
    }
    for (size_t m = 0; m < meshes_.size(); ++m)
        if (predicted_[m].allFinite()) meshes_[m].x = predicted_[m];
}

namespace {

// Gravity and, when fluidDensity != 0 (a closed mesh holding fluid), the hydrostatic pressure at
// the start positions x (#V x 3) integrated into the velocities v (#V x 3, in place; a fixed
// particle, invMass 0, keeps its own); then predicted = x + dt v (#V x 3). areas (#V) and
// pressure (#V x 3, N) are the pressure's by-products, scratch kept by the caller so a step
// does not allocate.
void predictMeshPositions(const Vertices& x, const Triangles& F, const Eigen::VectorXd& invMass, double fluidDensity,
                          double dt, const Vec3& g, Eigen::VectorXd& areas, Vertices& pressure, Vertices& v,
                          Vertices& predicted) {
    const bool pressurised = fluidDensity != 0.0;
    if (pressurised) {
        areas = vertexAreas(x, F);
        hydrostaticForces(x, F, areas, fluidDensity, g, pressure);
    }
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
        const double w = invMass(i);
        if (w == 0.0) continue;
        Vec3 a = g;
        if (pressurised) a += w * pressure.row(i).transpose();
        v.row(i) += dt * a.transpose();
    }
    predicted = x + dt * v;
}

// The step's collision constraints, generated once from the predicted positions (particles
// #P x 3, meshPredicted one #V x 3 per mesh) for the passes the pipeline runs: particle pairs
// (particle, particle) and particle-triangle contacts (particle, mesh, triangle), each within a
// margin of half a radius so a contact that closes during the sweeps is not missed.
void findStepContacts(const std::vector<Pass>& passes, const Vertices& particles, double radius,
                      const std::vector<ParticleMesh>& meshes, const std::vector<Vertices>& meshPredicted,
                      std::vector<std::array<int, 2>>& pairs, std::vector<std::array<int, 3>>& triangles) {
    auto has = [&](Pass p) { return std::find(passes.begin(), passes.end(), p) != passes.end(); };
    HashGrid grid;
    pairs.clear();
    triangles.clear();
    const double margin = 0.5 * radius;
    if (has(Pass::CollisionGrid)) grid.build(particles, 2.0 * radius + margin);
    if (has(Pass::ParticleParticle)) findParticlePairs(particles, radius, margin, grid, pairs);
    if (has(Pass::ParticleTriangle)) {
        for (size_t mi = 0; mi < meshes.size(); ++mi)
            if (meshes[mi].collidesWithParticles)
                findParticleTriangles(particles, radius, margin, grid, meshPredicted[mi], meshes[mi].F, int(mi),
                                      triangles);
    }
}

// One sweep over the collision constraints, in the source system's order (particle pairs,
// particle-triangle, then the planes when withPlanes), moving the predicted positions of the
// particles (#P x 3) and of the meshes (one #V x 3 each) in place. A particle weighs wp = 1/mass.
void projectStepCollisions(const std::vector<std::array<int, 2>>& pairs,
                           const std::vector<std::array<int, 3>>& triangles, const std::vector<ParticleMesh>& meshes,
                           const std::vector<Plane>& planes, bool withPlanes, double radius, double wp,
                           double collisionStiffness, Vertices& particlePredicted,
                           std::vector<Vertices>& meshPredicted) {
    Vec3 d1, d2, d3, d4;
    for (const auto& pr : pairs)
        if (projectParticleParticle(particlePredicted.row(pr[0]), particlePredicted.row(pr[1]), wp, wp, 2.0 * radius,
                                    d1, d2)) {
            particlePredicted.row(pr[0]) += collisionStiffness * d1.transpose();
            particlePredicted.row(pr[1]) += collisionStiffness * d2.transpose();
        }
    for (const auto& pt : triangles) {
        const ParticleMesh& m = meshes[size_t(pt[1])];
        Vertices& X = meshPredicted[size_t(pt[1])];
        const int a = m.F(pt[2], 0), b = m.F(pt[2], 1), c = m.F(pt[2], 2);
        if (projectParticleTriangle(particlePredicted.row(pt[0]), X.row(a), X.row(b), X.row(c), wp,
                                    Vec3(m.invMass(a), m.invMass(b), m.invMass(c)), radius, d1, d2, d3, d4)) {
            particlePredicted.row(pt[0]) += d1.transpose();
            X.row(a) += d2.transpose();
            X.row(b) += d3.transpose();
            X.row(c) += d4.transpose();
        }
    }
    if (!withPlanes) return;
    const Eigen::Index np = particlePredicted.rows();
    for (const Plane& pl : planes) {
        for (Eigen::Index i = 0; i < np; ++i)
            if (projectPlane(particlePredicted.row(i), pl.normal, pl.offset, radius, d1))
                particlePredicted.row(i) += d1.transpose();
        for (size_t mi = 0; mi < meshes.size(); ++mi) {
            if (!meshes[mi].collidesWithPlanes) continue;
            Vertices& X = meshPredicted[mi];
            for (Eigen::Index i = 0; i < X.rows(); ++i)
                if (meshes[mi].invMass(i) > 0.0 && projectPlane(X.row(i), pl.normal, pl.offset, 0.0, d1))
                    X.row(i) += d1.transpose();
        }
    }
}

// The step's end for one mesh: velocities v = keep (predicted - x) / dt, then x = predicted
// (#V x 3 each). Fixed particles are never written: bitwise constant. positionChange (in/out)
// accumulates |dx| (L1) particle by particle, in the order the stop rule has always summed it.
void commitMeshStep(const Vertices& predicted, const Eigen::VectorXd& invMass, double keep, double dt, Vertices& x,
                    Vertices& v, double& positionChange) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
        if (invMass(i) == 0.0) continue;
        const Vec3 dx = predicted.row(i) - x.row(i);
        positionChange += dx.cwiseAbs().sum();
        v.row(i) = (keep / dt) * dx.transpose();
        x.row(i) = predicted.row(i);
    }
}

}  // namespace

StepStats ParticleSystem::step() {
    StepStats stats;
    const auto passes = pipeline();
    const double dt = settings_.dt;
    const Vec3 g = settings_.gravity;
    const bool xpbd = settings_.model == ConstraintModel::Xpbd;
    const bool hydro = std::find(passes.begin(), passes.end(), Pass::HydrostaticPressure) != passes.end();
    // External forces: gravity for everything that moves, hydrostatic pressure at the start positions.
    for (size_t mi = 0; mi < meshes_.size(); ++mi) {
        ParticleMesh& m = meshes_[mi];
        predictMeshPositions(m.x, m.F, m.invMass, hydro && m.closed ? m.fluidDensity : 0.0, dt, g, areas_[mi],
                             hydro_[mi], m.v, predicted_[mi]);
        lambdaEdges_[mi].setZero();
        lambdaBending_[mi].setZero();
        lambdaVolume_[mi] = 0.0;
    }
    Particles& P = particles_;
    const Eigen::Index np = P.x.rows();
    if (np) {
        P.v.rowwise() += (dt * g).transpose();
        particlePredicted_ = P.x + dt * P.v;
    }
    findStepContacts(passes, particlePredicted_, P.radius, meshes_, predicted_, particlePairs_, particleTriangles_);
    stats.contacts = int(particlePairs_.size() + particleTriangles_.size());
    const bool planes = std::find(passes.begin(), passes.end(), Pass::Planes) != passes.end();
    for (int it = 0; it < settings_.iterations; ++it) {
        // Collisions first, then the meshes' own constraints (the source system's order).
        projectStepCollisions(particlePairs_, particleTriangles_, meshes_, planes_, planes, P.radius, 1.0 / P.mass,
                              settings_.collisionStiffness, particlePredicted_, predicted_);
        for (size_t mi = 0; mi < meshes_.size(); ++mi) projectMeshConstraints(mi, xpbd, dt);
    }
    // Velocity update, damping, commit; a non-finite result is discarded (the guard).
    const double keep = 1.0 - std::clamp(settings_.damping, 0.0, 1.0);
    bool finite = particlePredicted_.rows() == 0 || particlePredicted_.allFinite();
    for (const auto& p : predicted_) finite = finite && p.allFinite();
    if (!finite) {
        stats.finite = false;
        for (auto& m : meshes_) m.v.setZero();
        if (np) P.v.setZero();
        return stats;
    }
    for (size_t mi = 0; mi < meshes_.size(); ++mi)
        commitMeshStep(predicted_[mi], meshes_[mi].invMass, keep, dt, meshes_[mi].x, meshes_[mi].v,
                       stats.positionChange);
    if (np) {
        stats.positionChange += (particlePredicted_ - P.x).cwiseAbs().sum();
        P.v = (keep / dt) * (particlePredicted_ - P.x);
        P.x = particlePredicted_;
    }
    return stats;
}

double ParticleSystem::mechanicalEnergy() const {
    double e = 0.0;
    const Vec3 g = settings_.gravity;
    for (const auto& m : meshes_)
        for (Eigen::Index i = 0; i < m.x.rows(); ++i) {
            if (m.invMass(i) == 0.0) continue;
            const double mass = 1.0 / m.invMass(i);
            e += 0.5 * mass * m.v.row(i).squaredNorm() - mass * g.dot(m.x.row(i).transpose());
        }
    for (Eigen::Index i = 0; i < particles_.x.rows(); ++i)
        e += 0.5 * particles_.mass * particles_.v.row(i).squaredNorm() - particles_.mass * g.dot(particles_.x.row(i).transpose());
    return e;
}

}  // namespace planner::physics

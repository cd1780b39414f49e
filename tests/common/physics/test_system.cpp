// ParticleSystem pipeline, collisions, scenarios and integrators.
#include <gtest/gtest.h>

#include <algorithm>

#include "planner/physics/bending.h"
#include "planner/physics/collisions.h"
#include "planner/physics/hydrostatic.h"
#include "planner/physics/integrators.h"
#include "planner/physics/particle_system.h"
#include "planner/physics/scenarios.h"
#include "planner/physics/test_shapes.h"
#include "planner/physics/vertex_areas.h"
#include "planner/physics/volume.h"

using namespace planner;
using namespace planner::physics;

namespace {
bool has(const std::vector<Pass>& p, Pass x) { return std::find(p.begin(), p.end(), x) != p.end(); }

ParticleMesh sphereMesh(bool closed) {
    const TriMesh s = makeIcosphere(2, 0.1, Vec3(0, 0.5, 0));
    ParticleMesh m;
    m.x = s.V;
    m.F = s.F;
    m.invMass = Eigen::VectorXd::Ones(s.V.rows());
    m.closed = closed;
    m.targetVolume = closedVolume(s.V, s.F);
    return m;
}
}  // namespace

TEST(ParticleSystem, PipelineRunsOnlyWhatTheSceneNeeds) {
    ParticleSystem a;
    a.addMesh(sphereMesh(false));
    auto p = a.pipeline();
    EXPECT_TRUE(has(p, Pass::Distance));
    EXPECT_FALSE(has(p, Pass::Volume));
    EXPECT_FALSE(has(p, Pass::CollisionGrid));
    EXPECT_FALSE(has(p, Pass::HydrostaticPressure));
    EXPECT_FALSE(has(p, Pass::Planes));
    EXPECT_FALSE(has(p, Pass::Bending));

    ParticleSystem hinged;  // bending only where a mesh has hinges
    ParticleMesh h = sphereMesh(false);
    h.hinges = bendingHinges(h.x, h.F);
    hinged.addMesh(h);
    EXPECT_TRUE(has(hinged.pipeline(), Pass::Bending));

    ParticleSystem b;
    ParticleMesh m = sphereMesh(true);
    m.fluidDensity = 1000;
    b.addMesh(m);
    p = b.pipeline();
    EXPECT_TRUE(has(p, Pass::Volume));
    EXPECT_TRUE(has(p, Pass::HydrostaticPressure));
    EXPECT_FALSE(has(p, Pass::ParticleParticle));

    ParticleSystem c;
    Particles q;
    q.x = Vertices::Zero(3, 3);
    q.x(1, 0) = 1, q.x(2, 0) = 2;
    c.setParticles(q);
    c.addPlane({});
    p = c.pipeline();
    EXPECT_TRUE(has(p, Pass::CollisionGrid));
    EXPECT_TRUE(has(p, Pass::ParticleParticle));
    EXPECT_TRUE(has(p, Pass::Planes));
    EXPECT_FALSE(has(p, Pass::Distance));
}

TEST(ParticleSystem, FixedParticlesNeverMoveBitwise) {
    ParticleSystem s;
    ParticleMesh m = sphereMesh(true);
    for (int i = 0; i < 10; ++i) m.invMass(i) = 0.0;
    const Vertices x0 = m.x;
    s.addMesh(m);
    s.stabilise(5);
    for (int k = 0; k < 50; ++k) s.step();
    for (int i = 0; i < 10; ++i) EXPECT_TRUE(s.mesh(0).x.row(i) == x0.row(i));
    EXPECT_TRUE(s.mesh(0).x.allFinite());
}

TEST(ParticleSystem, XpbdVolumeIsKeptWhileFalling) {
    StepSettings st;
    st.model = ConstraintModel::Xpbd;
    ParticleSystem s(st);
    ParticleMesh m = sphereMesh(true);
    m.edgeCompliance = 1e-4;
    s.addMesh(m);
    s.addPlane({});
    for (int k = 0; k < 120; ++k) ASSERT_TRUE(s.step().finite);
    EXPECT_NEAR(closedVolume(s.mesh(0).x, s.mesh(0).F), m.targetVolume, 1e-3 * m.targetVolume);
    EXPECT_GT(s.mesh(0).x.col(1).minCoeff(), -1e-3);  // planes come before the mesh constraints: ~1 % of r
}

TEST(Collisions, GridFindsExactlyTheClosePairs) {
    Vertices P(200, 3);
    for (int i = 0; i < 200; ++i) P.row(i) << std::sin(1.3 * i) * 3, std::cos(0.7 * i) * 3, std::sin(0.37 * i) * 3;
    HashGrid g;
    const double r = 0.3;
    g.build(P, 2 * r);
    std::vector<std::array<int, 2>> pairs;
    findParticlePairs(P, r, 0.0, g, pairs);
    std::vector<std::array<int, 2>> brute;
    for (int i = 0; i < 200; ++i)
        for (int j = i + 1; j < 200; ++j)
            if ((P.row(i) - P.row(j)).norm() < 2 * r) brute.push_back({i, j});
    EXPECT_EQ(pairs, brute);
}

TEST(Collisions, ParticleTriangleKernelPushesOutAndHandlesZeroArea) {
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), q(0.2, 0.2, 0.05);
    Vec3 dq, da, db, dc;
    ASSERT_TRUE(projectParticleTriangle(q, a, b, c, 1.0, Vec3::Zero(), 0.1, dq, da, db, dc));
    EXPECT_NEAR((q + dq).z(), 0.1, 1e-12);
    EXPECT_TRUE(da.isZero(0));
    // Zero-area triangle with the particle on it: no direction, no correction, no NaN.
    EXPECT_FALSE(projectParticleTriangle(a, a, a, a, 1.0, Vec3::Ones(), 0.1, dq, da, db, dc));
    EXPECT_TRUE(dq.allFinite());
}

TEST(Hydrostatic, ColumnHeightOfASphereIsItsChord) {
    const TriMesh s = makeIcosphere(3, 1.0);
    UpwardRayCaster caster(s.V, s.F, Vec3::UnitY());
    // The lowest vertex sees the whole diameter; the top one sees nothing.
    Eigen::Index lo, hi;
    s.V.col(1).minCoeff(&lo);
    s.V.col(1).maxCoeff(&hi);
    EXPECT_NEAR(caster.columnHeight(int(lo)), 2.0, 0.02);
    EXPECT_EQ(caster.columnHeight(int(hi)), 0.0);
    Vertices f;
    hydrostaticForces(s.V, s.F, vertexAreas(s.V, s.F), 1000.0, Vec3(0, -9.81, 0), f);
    EXPECT_LT(f(lo, 1), 0.0);  // along gravity
    EXPECT_EQ(f(hi, 1), 0.0);
}

TEST(Scenarios, AllRunStably) {
    for (auto k : {ScenarioKind::ParticleBox, ScenarioKind::FallingBall, ScenarioKind::ClothsAndBalls}) {
        const ScenarioStats s = runScenario(k, 60);
        EXPECT_TRUE(s.finite) << scenarioName(k);
        EXPECT_TRUE(std::isfinite(s.energy)) << scenarioName(k);
        EXPECT_GT(s.lowestPoint, -1.0) << scenarioName(k);  // nothing fell through the floor
        if (k == ScenarioKind::FallingBall) {
            EXPECT_NEAR(s.volume, s.initialVolume, 0.02 * s.initialVolume);
        }
        ScenarioKind back;
        EXPECT_TRUE(parseScenarioKind(scenarioName(k), back));
    }
}

TEST(Integrators, SymplecticSchemesKeepEnergyExplicitEulerGains) {
    double drift[6];
    for (int k = 0; k < 6; ++k) {
        MassSpringSystem s = makeHangingGrid(6, 1.0, 1.0, 200.0);
        s.gravity.setZero();
        s.x(7, 1) += 0.05;  // a pluck
        const double e0 = totalEnergy(s);
        for (int i = 0; i < 2000; ++i) integrate(s, Integrator(k), 1e-3);
        drift[k] = std::abs(totalEnergy(s) - e0) / e0;
        EXPECT_TRUE(s.x.allFinite()) << integratorName(Integrator(k));
        EXPECT_TRUE(s.x.row(0) == makeHangingGrid(6, 1.0, 1.0, 200.0).x.row(0));
    }
    EXPECT_LT(drift[int(Integrator::VelocityVerlet)], 0.05);
    EXPECT_LT(drift[int(Integrator::SymplecticEuler)], 0.1);
    EXPECT_LT(drift[int(Integrator::RungeKutta4)], 0.01);
    EXPECT_GT(drift[int(Integrator::ExplicitEuler)], drift[int(Integrator::VelocityVerlet)]);
}

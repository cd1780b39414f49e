// Long-range attachments (tether_constraint.h) and the cloth scene they settle.
#include <gtest/gtest.h>

#include <algorithm>

#include "planner/physics/particle_system.h"
#include "planner/physics/scenarios.h"
#include "planner/physics/tether_constraint.h"

using namespace planner;
using namespace planner::physics;

TEST(TetherKernel, OneSidedAndMeetsItsLengthInOneProjection) {
    const Vec3 anchor(1, 2, 3);
    Vec3 dx;
    EXPECT_FALSE(projectTether(anchor + Vec3(0.5, 0, 0), anchor, 1.0, dx));  // slack: untouched
    EXPECT_EQ(dx, Vec3::Zero());
    const Vec3 far = anchor + Vec3(3, 4, 0);  // 5 from the anchor
    ASSERT_TRUE(projectTether(far, anchor, 2.0, dx));
    EXPECT_NEAR((far + dx - anchor).norm(), 2.0, 1e-12);
    EXPECT_NEAR(dx.normalized().dot(Vec3(-3, -4, 0) / 5.0), 1.0, 1e-12);  // straight at the anchor
    EXPECT_FALSE(projectTether(anchor, anchor, 0.0, dx));                 // on the anchor: no direction
}

TEST(TetherKernel, OneTetherFromEveryFreeVertexToEveryFixedOne) {
    Vertices V(4, 3);
    V << 0, 0, 0, 3, 0, 0, 0, 4, 0, 3, 4, 0;
    Eigen::VectorXd w(4);
    w << 0, 1, 1, 0;
    const auto t = tethersToFixedVertices(V, w, 0.1);
    ASSERT_EQ(t.size(), 4u);
    for (const Tether& k : t) {
        EXPECT_EQ(w(k.anchor), 0.0);
        EXPECT_GT(w(k.vertex), 0.0);
        EXPECT_NEAR(k.maxLength, 1.1 * (V.row(k.vertex) - V.row(k.anchor)).norm(), 1e-12);
    }
}

TEST(TetherKernel, AParticleMeshRefusesATetherToAFreeParticle) {
    ParticleSystem s;
    ParticleMesh m;
    m.x = Vertices::Zero(2, 3);
    m.x(1, 0) = 1.0;
    m.invMass = Eigen::VectorXd::Ones(2);
    m.tethers = {{0, 1, 1.0}};
    EXPECT_THROW(s.addMesh(m), std::invalid_argument);
}

// The thesis's scene: four balls of 81 kg on cloths of 10 kg pinned at their corners. With edges
// that resisted compression and no tethers, the two finest cloths stretched to 2.1-2.8 x their
// rest length and their slack borders fluttered at 8-11 m/s for as long as it ran (6000 steps
// measured). Now every cloth and ball comes to rest, each ball on its cloth.
TEST(Scenarios, TheClothsAndBallsComeToRest) {
    auto scene = makeScenario(ScenarioKind::ClothsAndBalls);
    const auto passes = scene->system().pipeline();
    EXPECT_NE(std::find(passes.begin(), passes.end(), Pass::Tethers), passes.end());
    for (int i = 0; i < 2000; ++i) scene->step();
    const ParticleSystem& s = scene->system();
    for (int m = 0; m < s.meshCount(); ++m) {
        const ParticleMesh& cloth = s.mesh(m);
        double fastest = 0.0, stretch = 0.0;
        for (Eigen::Index i = 0; i < cloth.v.rows(); ++i) fastest = std::max(fastest, cloth.v.row(i).norm());
        for (size_t e = 0; e < cloth.edges.size(); ++e)
            stretch = std::max(stretch, (cloth.x.row(cloth.edges[e][0]) - cloth.x.row(cloth.edges[e][1])).norm() /
                                            cloth.restLength(Eigen::Index(e)));
        SCOPED_TRACE("cloth " + std::to_string(m));
        EXPECT_LT(fastest, 0.05);  // m/s
        EXPECT_LT(stretch, 1.3);
        const Vec3 ball = s.particles().x.row(m);
        EXPECT_LT(s.particles().v.row(m).norm(), 0.05);
        EXPECT_GT(ball.y(), 10.0 - 4.0);  // resting in its cloth (the cloths hang at y = 10), not fallen through
        EXPECT_LT(std::abs(ball.z()), 10.0);
    }
    // Nothing else in the scene library grew a tether pass.
    for (auto k : {ScenarioKind::ParticleBox, ScenarioKind::FallingBall}) {
        const auto p = makeScenario(k)->system().pipeline();
        EXPECT_EQ(std::find(p.begin(), p.end(), Pass::Tethers), p.end()) << scenarioName(k);
    }
}

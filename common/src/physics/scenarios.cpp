#include "planner/physics/scenarios.h"

#include <chrono>
#include <cmath>

#include "planner/physics/test_shapes.h"
#include "planner/physics/vertex_areas.h"
#include "planner/physics/volume.h"

namespace planner::physics {

const char* scenarioName(ScenarioKind k) {
    switch (k) {
        case ScenarioKind::ParticleBox: return "particle-box";
        case ScenarioKind::FallingBall: return "falling-ball";
        case ScenarioKind::ClothsAndBalls: return "cloths-and-balls";
    }
    return "?";
}

bool parseScenarioKind(const std::string& name, ScenarioKind& out) {
    for (auto k : {ScenarioKind::ParticleBox, ScenarioKind::FallingBall, ScenarioKind::ClothsAndBalls})
        if (name == scenarioName(k)) return out = k, true;
    return false;
}

StepStats Scenario::step() {
    const auto t0 = std::chrono::steady_clock::now();
    const StepStats s = system_.step();
    stats_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++stats_.steps;
    stats_.finite = stats_.finite && s.finite;
    stats_.contacts = s.contacts;
    stats_.energy = system_.mechanicalEnergy();
    double low = 1e300;
    for (int m = 0; m < system_.meshCount(); ++m) low = std::min(low, system_.mesh(m).x.col(1).minCoeff());
    if (system_.particles().x.rows()) low = std::min(low, system_.particles().x.col(1).minCoeff());
    stats_.lowestPoint = low;
    if (volumeMesh_ >= 0) {
        const auto& m = system_.mesh(volumeMesh_);
        stats_.volume = closedVolume(m.x, m.F, m.x.row(0).transpose());
    }
    afterStep();
    return s;
}

namespace {

// Every scene steps at 60 Hz with light damping; they differ in the constraint sweeps per step.
StepSettings sceneSettings(int iterations) {
    StepSettings s;
    s.iterations = iterations;
    s.damping = 0.01;
    return s;
}

class ParticleBox final : public Scenario {
public:
    ParticleBox() : Scenario(sceneSettings(3)) {
        // 20^3 particles in a lattice, slightly jittered so that the pile does not stay a lattice.
        const int n = 20;
        const double r = 0.4, gap = 2.02 * r, side = 20.0;
        Particles p;
        p.radius = r;
        p.mass = 0.286;
        p.x.resize(n * n * n, 3);
        int k = 0;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                for (int l = 0; l < n; ++l, ++k)
                    p.x.row(k) << -side / 2 + r + gap * i + 0.01 * std::sin(k), r + gap * j + 0.01 * std::cos(k),
                        -side / 2 + r + gap * l + 0.01 * std::sin(3.0 * k);
        system_.setParticles(p);
        system_.addPlane({Vec3::UnitY(), 0.0});
        system_.addPlane({Vec3::UnitX(), -side / 2});
        system_.addPlane({-Vec3::UnitX(), -side / 2});
        system_.addPlane({Vec3::UnitZ(), -side / 2});
        system_.addPlane({-Vec3::UnitZ(), -side / 2});
        system_.addPlane({-Vec3::UnitY(), -40.0});  // the lid: a closed box
    }
    ScenarioKind kind() const override { return ScenarioKind::ParticleBox; }

};

class FallingBall final : public Scenario {
public:
    FallingBall() : Scenario(sceneSettings(10)) {
        // Radius 1 dm in the thesis's decimetre models = 0.1 m here (its reported volume 0.00415 m^3).
        const TriMesh ball = makeIcosphere(3, 0.1, Vec3(0, 0.5, 0));
        ParticleMesh m;
        m.x = ball.V;
        m.F = ball.F;
        m.invMass = massesByArea(ball.V, ball.F, 1.0).cwiseInverse();
        m.edgeStiffness = 0.5;
        m.closed = true;
        m.targetVolume = closedVolume(ball.V, ball.F);
        m.fluidDensity = 1000.0;
        m.collidesWithParticles = false;
        volumeMesh_ = system_.addMesh(m);
        system_.addPlane({Vec3::UnitY(), 0.0});
        stats_.initialVolume = stats_.volume = m.targetVolume;
    }
    ScenarioKind kind() const override { return ScenarioKind::FallingBall; }

};

class ClothsAndBalls final : public Scenario {
public:
    ClothsAndBalls() : Scenario(sceneSettings(10)) {
        // Four 20 x 20 cloths side by side, each with its own density; corners pinned.
        const int res[4] = {16, 22, 30, 36};  // 2936 vertices, 5464 triangles in all
        const double side = 20.0;
        Particles balls;
        balls.radius = 4.0;
        balls.mass = 81.0;
        balls.x.resize(4, 3);
        for (int c = 0; c < 4; ++c) {
            const double cx = (c - 1.5) * (side + 4.0);
            const TriMesh cloth = makeClothGrid(res[c], side, 10.0, cx, 0.0);
            ParticleMesh m;
            m.x = cloth.V;
            m.F = cloth.F;
            m.invMass = massesByArea(cloth.V, cloth.F, 10.0).cwiseInverse();
            const int n = res[c];
            for (int corner : {0, n - 1, n * (n - 1), n * n - 1}) m.invMass(corner) = 0.0;
            m.edgeStiffness = 1.0;
            // Cloth resists stretch, not compression: edges that fought a buckle kept the slack
            // border fluttering at 4-11 m/s for ever. Tethers to the pinned corners (10 % slack, a
            // woven cloth's stretch under load) carry the ball's weight, which the chain of edges
            // relaxed one edge per sweep: the finest cloth stretched to 2.8 x its rest length.
            m.edgesResistCompression = false;
            m.tethers = tethersToFixedVertices(m.x, m.invMass, 0.10);
            m.collidesWithPlanes = false;
            system_.addMesh(m);
            balls.x.row(c) << cx + 1.0 * c, 20.0 + 2.0 * c, 0.5 * c;
        }
        system_.setParticles(balls);
    }
    ScenarioKind kind() const override { return ScenarioKind::ClothsAndBalls; }

};

}  // namespace

std::unique_ptr<Scenario> makeScenario(ScenarioKind kind) {
    switch (kind) {
        case ScenarioKind::ParticleBox: return std::make_unique<ParticleBox>();
        case ScenarioKind::FallingBall: return std::make_unique<FallingBall>();
        case ScenarioKind::ClothsAndBalls: return std::make_unique<ClothsAndBalls>();
    }
    return nullptr;
}

ScenarioStats runScenario(ScenarioKind kind, int steps) {
    auto s = makeScenario(kind);
    for (int i = 0; i < steps; ++i) s->step();
    return s->stats();
}

}  // namespace planner::physics

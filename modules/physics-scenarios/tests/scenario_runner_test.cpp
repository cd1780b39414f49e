#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>

#include "scenario_models.h"
#include "scenario_runner.h"

using namespace planner;

namespace {

scenarios::RunReport runAndWait(physics::ScenarioKind kind, int steps, bool cancelEarly = false) {
    scenarios::ScenarioRunner runner;
    std::mutex m;
    std::condition_variable cv;
    std::optional<scenarios::RunReport> result;
    runner.start(kind, steps, {}, [&](scenarios::RunReport r) {
        std::lock_guard<std::mutex> lock(m);
        result = std::move(r);
        cv.notify_one();
    });
    if (cancelEarly) runner.cancel();
    std::unique_lock<std::mutex> lock(m);
    cv.wait(lock, [&] { return result.has_value(); });
    lock.unlock();
    runner.join();
    return *result;
}

}  // namespace

TEST(PhysicsScenarios, TheFallingBallRunsFinitelyAndKeepsItsVolume) {
    const auto report = runAndWait(physics::ScenarioKind::FallingBall, 120);
    EXPECT_TRUE(report.stats.finite);
    EXPECT_EQ(report.stats.steps, 120);
    ASSERT_GT(report.stats.initialVolume, 0.0);
    EXPECT_NEAR(report.stats.volume / report.stats.initialVolume, 1.0, 0.05);
    ASSERT_FALSE(report.meshes.empty());
    EXPECT_TRUE(report.meshes[0].V.allFinite());
}

TEST(PhysicsScenarios, CancelStopsTheRunAtOnce) {
    const auto report = runAndWait(physics::ScenarioKind::ParticleBox, 1000000, true);
    EXPECT_TRUE(report.cancelled);
    EXPECT_LT(report.stats.steps, 1000000);
}

TEST(PhysicsScenarios, ParticlesBecomeAClosedMeshInDecimetres) {
    Vertices p(2, 3);
    p << 0, 0, 0, 1, 0, 0;
    const TriMesh mesh = scenarios::particlesAsMesh(p, 0.1);
    EXPECT_EQ(mesh.V.rows(), 12);
    EXPECT_EQ(mesh.F.rows(), 16);
    EXPECT_DOUBLE_EQ(mesh.V.col(0).maxCoeff(), 11.0);  // (1 m + 0.1 m) in dm
}

#include "scenario_runner.h"

#include <chrono>
#include <stdexcept>

namespace planner::scenarios {

Json toJson(const RunReport& r) {
    return Json{{"scenario", physics::scenarioName(r.kind)},
                {"steps", r.stats.steps},
                {"cancelled", r.cancelled},
                {"finite", r.stats.finite},
                {"seconds", r.stats.seconds},
                {"steps_per_second", r.stepsPerSecond},
                {"energy_j", r.stats.energy},
                {"volume_m3", r.stats.volume},
                {"initial_volume_m3", r.stats.initialVolume},
                {"contacts", r.stats.contacts},
                {"lowest_point_m", r.stats.lowestPoint},
                {"pipeline", r.pipeline}};
}

ScenarioRunner::~ScenarioRunner() {
    cancel();
    join();
}

void ScenarioRunner::join() {
    if (worker_.joinable()) worker_.join();
}

void ScenarioRunner::cancel() { cancel_ = true; }

void ScenarioRunner::start(physics::ScenarioKind kind, int steps, Progress progress, Done done) {
    if (running_) throw std::logic_error("a scene is already running");
    join();
    cancel_ = false;
    running_ = true;
    worker_ = std::thread([this, kind, steps, progress = std::move(progress), done = std::move(done)] {
        RunReport report;
        report.kind = kind;
        auto scene = physics::makeScenario(kind);
        for (physics::Pass pass : scene->system().pipeline()) report.pipeline.emplace_back(physics::passName(pass));
        auto lastReport = std::chrono::steady_clock::now();
        const auto start = lastReport;
        for (int i = 0; i < steps && !cancel_; ++i) {
            scene->step();
            const auto now = std::chrono::steady_clock::now();
            if (progress && now - lastReport > std::chrono::milliseconds(50)) {
                progress(i + 1, steps, scene->stats());
                lastReport = now;
            }
            if (!scene->stats().finite) break;
        }
        report.stats = scene->stats();
        report.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        report.cancelled = cancel_;
        report.stepsPerSecond = report.stats.seconds > 0 ? report.stats.steps / report.stats.seconds : 0.0;
        for (int m = 0; m < scene->system().meshCount(); ++m) {
            const auto& mesh = scene->system().mesh(m);
            report.meshes.push_back(TriMesh{mesh.x, mesh.F});
        }
        report.particles = scene->system().particles().x;
        report.particleRadius = scene->system().particles().radius;
        running_ = false;
        if (done) done(std::move(report));
    });
}

}  // namespace planner::scenarios

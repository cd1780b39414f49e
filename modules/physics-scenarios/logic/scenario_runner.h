#pragma once
// Runs one of the source system's scenes on a worker thread, cancellable, with progress.
// Free of the module ABI so that it is tested alone.
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "planner/json.h"
#include "planner/mesh.h"
#include "planner/physics/scenarios.h"

namespace planner::scenarios {

struct RunReport {
    physics::ScenarioKind kind{};
    physics::ScenarioStats stats;
    bool cancelled = false;
    double stepsPerSecond = 0.0;
    std::vector<std::string> pipeline;  // the passes the scene needed
    std::vector<TriMesh> meshes;        // final state, metres
    Vertices particles;                 // final free particles, metres
    double particleRadius = 0.0;
};

Json toJson(const RunReport& report);

class ScenarioRunner {
public:
    using Progress = std::function<void(int step, int steps, const physics::ScenarioStats&)>;  // worker thread
    using Done = std::function<void(RunReport)>;                                                // worker thread

    ~ScenarioRunner();  // cancels and joins
    // main thread. Throws std::logic_error if a run is going on.
    void start(physics::ScenarioKind kind, int steps, Progress progress, Done done);
    void cancel();       // any thread; returns at once
    bool running() const { return running_; }
    void join();         // main thread

private:
    std::thread worker_;
    std::atomic<bool> cancel_{false};
    std::atomic<bool> running_{false};
};

}  // namespace planner::scenarios

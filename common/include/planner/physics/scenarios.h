#pragma once
// The source system's example scenes (thesis §4.5), headless: build one, step it, read its stats.
// (The thesis's `Simulation` subclasses; the host draws `system()`'s meshes and particles.)
#include <memory>
#include <string>

#include "planner/export.h"
#include "planner/physics/particle_system.h"

namespace planner::physics {

enum class ScenarioKind {
    ParticleBox,    // 8000 particles (r 0.4, m 0.286) in a closed box under gravity, colliding
    FallingBall,    // a ball (642 vertices, r 1 dm = 0.1 m) falls on a plane: volume + hydrostatic pressure
    ClothsAndBalls  // 4 cloths of several densities (mass 10) with 4 balls (r 4, m 81) dropped on them
};

PLANNER_API const char* scenarioName(ScenarioKind kind);  // "particle-box" | "falling-ball" | "cloths-and-balls"
PLANNER_API bool parseScenarioKind(const std::string& name, ScenarioKind& out);

struct ScenarioStats {
    int steps = 0;
    bool finite = true;          // no NaN/Inf appeared
    double energy = 0.0;         // kinetic + gravitational potential, J
    double volume = 0.0;         // closed mesh volume (FallingBall), m^3; 0 otherwise
    double initialVolume = 0.0;
    double seconds = 0.0;
    int contacts = 0;            // collision constraints in the last step
    double lowestPoint = 0.0;    // min y over everything (a tunnelling check)
};

class PLANNER_API Scenario {
public:
    virtual ~Scenario() = default;
    virtual ScenarioKind kind() const = 0;
    ParticleSystem& system() { return system_; }
    StepStats step();
    ScenarioStats stats() const { return stats_; }

protected:
    explicit Scenario(StepSettings s) : system_(s) {}
    virtual void afterStep() {}
    ParticleSystem system_;
    ScenarioStats stats_;
    int volumeMesh_ = -1;
};

PLANNER_API std::unique_ptr<Scenario> makeScenario(ScenarioKind kind);

// Builds the scene and runs it for `steps` steps.
PLANNER_API ScenarioStats runScenario(ScenarioKind kind, int steps);

}  // namespace planner::physics

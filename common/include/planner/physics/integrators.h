#pragma once
// Force-based mass-spring integrators the thesis reviews (§3), for the stability comparison:
// the same spring system advanced by each scheme.
#include <array>
#include <vector>

#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::physics {

enum class Integrator { ExplicitEuler, Midpoint, RungeKutta4, Verlet, VelocityVerlet, SymplecticEuler };
PLANNER_API const char* integratorName(Integrator integrator);

struct MassSpringSystem {
    Vertices x, v;                          // #V x 3
    Vertices xPrevious;                     // #V x 3, for position Verlet (filled on first use)
    Eigen::VectorXd mass;                   // #V, kg; fixed vertices: fixed[i] = true
    std::vector<bool> fixed;                // #V (empty = none)
    std::vector<std::array<int, 2>> springs;
    Eigen::VectorXd restLength;             // per spring
    double stiffness = 100.0;               // N/m
    double springDamping = 0.0;             // N s/m along the spring
    Vec3 gravity = Vec3(0, -9.81, 0);
};

// Forces (out, #V x 3) at positions x and velocities v (zero rows for fixed vertices).
PLANNER_API void massSpringForces(const MassSpringSystem& s, const Vertices& x, const Vertices& v, Vertices& f);

// Advances s by one step dt.
PLANNER_API void integrate(MassSpringSystem& s, Integrator integrator, double dt);

// Kinetic + spring + gravitational energy, J.
PLANNER_API double totalEnergy(const MassSpringSystem& s);

// A hanging cloth-like grid, n x n, corners fixed, for comparisons.
PLANNER_API MassSpringSystem makeHangingGrid(int n, double side, double mass, double stiffness);

}  // namespace planner::physics

#pragma once
#include <atomic>
#include <functional>
#include <vector>

#include "planner/export.h"
#include "planner/geometry/rigid_transform.h"
#include "planner/mesh.h"

namespace planner::geometry {

struct IcpOptions {
    RigidTransform initial;         // start from this (e.g. a landmark alignment)
    int maxIterations = 60;
    double keepFraction = 0.9;      // trimmed ICP: the best-matching share of the pairs drives each step
    // #A (or empty): 1 = this vertex of A never drives the alignment (the graft area, a region
    // that changed between the scans).
    std::vector<char> excluded;
    // Converged when an iteration moves every sample by less than this (A's unit; 0 = 1e-6 of
    // A's bounding-box diagonal), or when the RMS has not changed by 1e-6 of itself in 5 iterations.
    double tolerance = 0.0;
    int maxSamples = 30000;         // vertices of A used, evenly strided (all when fewer)
    const std::atomic<bool>* cancel = nullptr;      // polled every iteration; set: returns at once
    std::function<void(int iteration, double rms)> onIteration;  // progress (the calling thread)
};

struct IcpResult {
    RigidTransform transform;   // maps A onto B
    int iterations = 0;
    bool converged = false;
    bool cancelled = false;
    double rmsResidual = 0.0;   // RMS point-to-surface distance of the kept pairs, A's unit
    int pairsUsed = 0;          // kept pairs in the last iteration
};

// Rigid alignment of surface A (moving) onto surface B (fixed), point-to-plane ICP (Chen &
// Medioni; linearised rotation, re-orthonormalised by the exponential map each step):
// each iteration pairs every sample vertex of A (moved by the current transform) with its
// closest point on B's triangles, drops the pairs whose closest point is beside B's open
// boundary (signed_distance_to_surface.h's "not covered") and the excluded vertices, keeps the
// `keepFraction` with the smallest distances, and solves the 6 x 6 least squares of
// Σ ((R a + t - b) · n)², n the mean of B's pseudo-normal at b and A's (moved) vertex normal at a
// (symmetric point-to-plane, Rusinkiewicz 2019: noise on either surface does not bias the rotation
// the way B's normals alone do). Throws std::invalid_argument for an
// empty mesh or when fewer than 6 pairs remain.
PLANNER_API IcpResult rigidAlignIcp(const TriMesh& a, const TriMesh& b, const IcpOptions& options = {});

}  // namespace planner::geometry

#pragma once
#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::geometry {

struct HausdorffDistance {
    double max = 0.0;       // symmetric: max(maxAToB, maxBToA)
    double mean = 0.0;      // mean over all samples of both sides
    double maxAToB = 0.0;   // largest distance of a sample of A to the surface B
    double maxBToA = 0.0;
};

// Symmetric Hausdorff distance between two surfaces, point-to-triangle: each side is sampled
// at its vertices, its triangle centroids and its edge midpoints, and every sample is measured
// to the closest point of the other side's triangles (a TriangleBvh), not to its vertices.
// The true Hausdorff distance can exceed the sampled one by up to about the sample spacing;
// for meshes that share a surface (a mesh and its subdivision) the result is ~0 exactly.
// Throws std::invalid_argument for an empty mesh. Mesh unit.
PLANNER_API HausdorffDistance hausdorffDistance(const TriMesh& a, const TriMesh& b);

}  // namespace planner::geometry

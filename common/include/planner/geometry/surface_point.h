#pragma once
#include "planner/mesh.h"

namespace planner::geometry {

// A point on a mesh surface: the triangle it lies in, its barycentric coordinates there
// (summing to 1, weights of F(triangle, 0..2)), and its 3D position.
struct SurfacePoint {
    int triangle = -1;
    Vec3 barycentric = Vec3::Zero();
    Vec3 position = Vec3::Zero();
};

}  // namespace planner::geometry

#pragma once
#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::geometry {

// Volume between two states of the same surface patch (same triangles F, same vertex count;
// typically the region before and after a simulation, whose boundary did not move): the
// signed volume of the closed surface made of `after` plus `before` with its triangles
// reversed. Positive when `after` lies outside `before` (on the side its normals point to).
// Uses one common point (the centroid of `before`) for every tetrahedron, so the value is
// right even though the two patches share no vertex indices. When the boundaries differ
// the result also counts the thin band the boundary swept, which is the usual convention.
// In the mesh unit cubed (the caller converts to cm³). Throws std::invalid_argument when the
// connectivity differs.
PLANNER_API double volumeBetween(const TriMesh& before, const TriMesh& after);

}  // namespace planner::geometry

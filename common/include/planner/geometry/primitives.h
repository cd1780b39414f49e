#pragma once
// Analytic test shapes, useful as fixtures everywhere (the thesis's ball is icosphere(3, 1):
// 642 vertices, 1280 triangles).
#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::geometry {

// An icosahedron subdivided `level` times 1->4, every vertex projected onto the sphere of
// `radius` centred at the origin; outward triangles. level 0: 12 vertices, 20 triangles;
// level L: 10·4^L + 2 vertices, 20·4^L triangles. Throws std::invalid_argument for level < 0
// or > 8, or radius <= 0.
PLANNER_API TriMesh icosphere(int level, double radius);

// A flat disc in the plane z = 0, centred at the origin, normal +z: a centre vertex and
// `rings` concentric rings, ring k of 6k vertices at radius k·radius/rings (ring vertex 0 on
// +x). Its boundary is the regular 6·rings-gon, so its area is exactly
// ½·n·radius²·sin(2π/n), n = 6·rings. Throws std::invalid_argument for rings < 1 or radius <= 0.
PLANNER_API TriMesh flatDisc(double radius, int rings);

}  // namespace planner::geometry

#pragma once
// What a finished scene looks like as models of the store (decimetres).
#include <vector>

#include "planner/mesh.h"

namespace planner::scenarios {

// A small octahedron per particle, so a particle cloud is a mesh the host can draw.
// particles: #P x 3 in metres; returns decimetres.
TriMesh particlesAsMesh(const Vertices& particles, double radius);
// metres -> decimetres
TriMesh toDecimetres(const TriMesh& metres);

}  // namespace planner::scenarios

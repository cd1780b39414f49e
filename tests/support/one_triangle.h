#pragma once
// The smallest model a store or a module accepts: one triangle in the z = 0 plane.
#include "planner/mesh.h"

namespace planner::test {

inline TriMesh oneTriangle() {
    TriMesh mesh;
    mesh.V.resize(3, 3);
    mesh.V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
    mesh.F.resize(1, 3);
    mesh.F << 0, 1, 2;
    return mesh;
}

}  // namespace planner::test

#pragma once
// The smallest valid mesh, for tests of the model store and of what a module sees of it (one
// definition: the CI compiles several test files as one unit).
#include "planner/mesh.h"

namespace planner::test {

// V 3 x 3 (the unit right triangle in z = 0), F 1 x 3.
inline TriMesh oneTriangle() {
    TriMesh mesh;
    mesh.V.resize(3, 3);
    mesh.V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
    mesh.F.resize(1, 3);
    mesh.F << 0, 1, 2;
    return mesh;
}

}  // namespace planner::test

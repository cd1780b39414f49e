#pragma once
// The bump scenes are in millimetres, the compare logic's models in decimetres (one definition:
// the CI compiles several test files as one unit).
#include <vector>

#include "numbers.h"
#include "planner/mesh.h"

namespace planner::test {

inline TriMesh toDm(const TriMesh& mm) { return TriMesh{mm.V * kDmPerMm, mm.F}; }
inline std::vector<Vec3> toDm(const std::vector<Vec3>& mm) {
    std::vector<Vec3> out;
    for (const Vec3& p : mm) out.push_back(p * kDmPerMm);
    return out;
}

}  // namespace planner::test

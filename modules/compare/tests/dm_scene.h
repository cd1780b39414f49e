#pragma once
// The compare tests build their scenes in mm (bump_scene.h); the module works in dm.
#include <vector>

#include "numbers.h"
#include "planner/mesh.h"

namespace planner::compare::test {

inline TriMesh toDm(const TriMesh& mm) { return TriMesh{mm.V * planner::test::kDmPerMm, mm.F}; }
inline std::vector<Vec3> toDm(const std::vector<Vec3>& mm) {
    std::vector<Vec3> out;
    for (const Vec3& p : mm) out.push_back(p * planner::test::kDmPerMm);
    return out;
}

}  // namespace planner::compare::test

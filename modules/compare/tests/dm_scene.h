#pragma once
// The compare tests build their scenes in mm (bump_scene.h); the module works in dm.
#include <vector>

#include "planner/mesh.h"
#include "planner/units.h"

namespace planner::test {

inline TriMesh toDm(const TriMesh& mm) { return TriMesh{mm.V * kDmPerMm, mm.F}; }
inline std::vector<Vec3> toDm(const std::vector<Vec3>& mm) {
    std::vector<Vec3> out;
    for (const Vec3& p : mm) out.push_back(p * kDmPerMm);
    return out;
}

}  // namespace planner::test

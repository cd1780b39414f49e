#include "logic/region_overlay.h"

#include <unordered_map>
#include <vector>

namespace planner::fat_grafting {

TriMesh regionMesh(const geometry::Region& region) {
    const TriMesh& s = region.surface;
    std::unordered_map<int, int> renumbered;
    std::vector<int> used;  // surface vertex of each new vertex
    std::vector<Eigen::Vector3i> faces;
    for (int t : region.triangles) {
        if (t < 0 || t >= s.F.rows()) continue;
        Eigen::Vector3i f;
        for (int k = 0; k < 3; ++k) {
            const int v = s.F(t, k);
            auto [it, added] = renumbered.emplace(v, static_cast<int>(used.size()));
            if (added) used.push_back(v);
            f[k] = it->second;
        }
        faces.push_back(f);
    }
    TriMesh out;
    out.V.resize(static_cast<Eigen::Index>(used.size()), 3);
    for (size_t i = 0; i < used.size(); ++i) out.V.row(static_cast<Eigen::Index>(i)) = s.V.row(used[i]);
    out.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
    for (size_t i = 0; i < faces.size(); ++i) out.F.row(static_cast<Eigen::Index>(i)) = faces[i].transpose();
    return out;
}

}  // namespace planner::fat_grafting

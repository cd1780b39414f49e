#include "logic/region_overlay.h"

#include <unordered_map>

namespace planner::fat_grafting {

Json regionMeshJson(const geometry::Region& region) {
    const TriMesh& s = region.surface;
    std::unordered_map<int, int> renumbered;
    Json vertices = Json::array(), triangles = Json::array();
    for (int t : region.triangles) {
        if (t < 0 || t >= s.F.rows()) continue;
        Json tri = Json::array();
        for (int k = 0; k < 3; ++k) {
            const int v = s.F(t, k);
            auto [it, added] = renumbered.emplace(v, static_cast<int>(renumbered.size()));
            if (added) vertices.push_back({s.V(v, 0), s.V(v, 1), s.V(v, 2)});
            tri.push_back(it->second);
        }
        triangles.push_back(std::move(tri));
    }
    return Json{{"vertices", std::move(vertices)}, {"triangles", std::move(triangles)}};
}

Json regionCurveJson(const geometry::Region& region) {
    Json out = Json::array();
    for (const Vec3& p : region.curve) out.push_back({p.x(), p.y(), p.z()});
    return out;
}

}  // namespace planner::fat_grafting

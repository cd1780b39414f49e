#pragma once
// Shared fixtures: a sphere "head" of radius 1 dm and a ring of markers around its +z pole.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "planner/geometry/primitives.h"
#include "planner/json.h"
#include "planner/mesh.h"

namespace planner::fat_grafting::test {

inline TriMesh sphereDm(int level = 3) { return geometry::icosphere(level, 1.0); }

// `n` markers on the unit sphere at polar angle `thetaDeg` around +z (dm).
inline std::vector<Vec3> capRing(double thetaDeg = 25.0, int n = 8) {
    std::vector<Vec3> out;
    const double t = thetaDeg * M_PI / 180.0;
    for (int i = 0; i < n; ++i) {
        const double p = 2.0 * M_PI * i / n;
        out.emplace_back(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
    }
    return out;
}

inline Json positionJson(const Vec3& p) { return Json::array({p.x(), p.y(), p.z()}); }

// A Slicer markups file with the given positions (dm -> mm).
inline std::string writeMarkupsFile(const std::string& path, const std::vector<Vec3>& dm) {
    Json points = Json::array();
    int i = 1;
    for (const auto& p : dm)
        points.push_back({{"id", std::to_string(i)}, {"label", "P-" + std::to_string(i++)},
                          {"position", {p.x() * 100, p.y() * 100, p.z() * 100}}});
    Json doc{{"markups", {{{"type", "ClosedCurve"}, {"coordinateUnits", "mm"}, {"controlPoints", points}}}}};
    std::ofstream(path) << doc.dump(2);
    return path;
}

inline std::string tempPath(const std::string& name) {
    return std::string(::testing::TempDir()) + "fg-" + std::to_string(::getpid()) + "-" + name;
}

}  // namespace planner::fat_grafting::test

#include "logic/far_strays.h"

#include <algorithm>
#include <cstdio>

namespace planner::fat_grafting {
namespace {

double median(std::vector<double> values) {
    const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end());
    return *mid;
}

}  // namespace

FarStrays findFarStrays(const TriMesh& mesh, double factor) {
    FarStrays out;
    std::vector<char> referenced(static_cast<std::size_t>(mesh.vertexCount()), 0);
    for (Eigen::Index t = 0; t < mesh.triangleCount(); ++t)
        for (int k = 0; k < 3; ++k) {
            const int v = mesh.F(t, k);
            if (v >= 0 && v < mesh.vertexCount()) referenced[static_cast<std::size_t>(v)] = 1;
        }
    std::vector<int> used;
    for (std::size_t v = 0; v < referenced.size(); ++v)
        if (referenced[v]) used.push_back(static_cast<int>(v));
    if (used.size() < 4) return out;
    // Median and quantile, not mean and maximum: a stray 100 m away must not move them.
    for (int k = 0; k < 3; ++k) {
        std::vector<double> c;
        c.reserve(used.size());
        for (int v : used) c.push_back(mesh.V(v, k));
        out.centre[k] = median(std::move(c));
    }
    std::vector<double> distance(used.size());
    for (std::size_t i = 0; i < used.size(); ++i) distance[i] = (mesh.V.row(used[i]).transpose() - out.centre).norm();
    std::vector<double> sorted = distance;
    const auto q = sorted.begin() + static_cast<std::ptrdiff_t>((sorted.size() - 1) * 95 / 100);
    std::nth_element(sorted.begin(), q, sorted.end());
    out.bulkRadius = *q;
    if (!(out.bulkRadius > 0)) return out;
    out.limit = factor * out.bulkRadius;
    for (std::size_t i = 0; i < used.size(); ++i)
        if (distance[i] > out.limit) {
            out.vertices.push_back(used[i]);
            if (distance[i] > out.farthestDistance) {
                out.farthestDistance = distance[i];
                out.farthest = used[i];
            }
        }
    return out;
}

std::string farStraysMessage(const FarStrays& strays, double mmPerUnit) {
    if (strays.vertices.empty()) return {};
    char text[400];
    const std::size_t others = strays.vertices.size() - 1;
    std::snprintf(text, sizeof text,
                  "the model has %zu stray %s far from the rest of it: vertex %d is %.0f mm from the model's "
                  "centre, while 95 %% of the surface lies within %.0f mm of it%s",
                  strays.vertices.size(), strays.vertices.size() == 1 ? "vertex" : "vertices", strays.farthest,
                  strays.farthestDistance * mmPerUnit, strays.bulkRadius * mmPerUnit,
                  others ? " (the others are farther than " : "");
    std::string out = text;
    if (others) {
        std::snprintf(text, sizeof text, "%.0f mm too)", strays.limit * mmPerUnit);
        out += text;
    }
    return out;
}

bool straysReach(const TriMesh& mesh, const FarStrays& strays, const Vec3& centre, double radius) {
    if (strays.vertices.empty()) return false;
    auto isStray = [&](int v) { return std::binary_search(strays.vertices.begin(), strays.vertices.end(), v); };
    for (Eigen::Index t = 0; t < mesh.triangleCount(); ++t) {
        bool hasStray = false;
        for (int k = 0; k < 3; ++k) hasStray = hasStray || isStray(mesh.F(t, k));
        if (!hasStray) continue;
        for (int k = 0; k < 3; ++k) {
            const int v = mesh.F(t, k);
            if (!isStray(v) && (mesh.V.row(v).transpose() - centre).norm() <= radius) return true;
        }
    }
    return false;
}

}  // namespace planner::fat_grafting

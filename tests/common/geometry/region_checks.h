#pragma once
// Invariants every Region must satisfy, checked with gtest assertions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <set>

#include "planner/geometry/area.h"
#include "planner/geometry/boundary_loops.h"
#include "planner/geometry/closing.h"
#include "planner/geometry/connected_components.h"
#include "planner/geometry/is_closed_manifold.h"
#include "planner/geometry/region.h"
#include "planner/geometry/volume.h"

namespace planner::geometry::testing {

// The region's triangles as a mesh of its own (local indices in region.vertices order).
inline TriMesh regionPatch(const Region& region) {
    std::map<int, int> local;
    TriMesh m;
    m.V.resize(static_cast<Eigen::Index>(region.vertices.size()), 3);
    for (size_t i = 0; i < region.vertices.size(); ++i) {
        local[region.vertices[i]] = static_cast<int>(i);
        m.V.row(static_cast<Eigen::Index>(i)) = region.surface.V.row(region.vertices[i]);
    }
    m.F.resize(static_cast<Eigen::Index>(region.triangles.size()), 3);
    for (size_t t = 0; t < region.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            m.F(static_cast<Eigen::Index>(t), k) = local.at(region.surface.F(region.triangles[t], k));
    return m;
}

inline void expectRegionInvariants(const TriMesh& input, const Region& region) {
    // The input's vertices come first, bitwise unchanged.
    ASSERT_GE(region.surface.V.rows(), input.V.rows());
    EXPECT_EQ(0, std::memcmp(region.surface.V.data(), input.V.data(), sizeof(double) * 3 * input.V.rows()));
    // Cutting triangles keeps the surface: same total area.
    EXPECT_NEAR(surfaceArea(region.surface), surfaceArea(input), 1e-9 * surfaceArea(input));
    ASSERT_FALSE(region.triangles.empty());
    EXPECT_TRUE(std::is_sorted(region.triangles.begin(), region.triangles.end()));
    EXPECT_TRUE(std::is_sorted(region.vertices.begin(), region.vertices.end()));
    std::set<int> used;
    for (int t : region.triangles)
        for (int k = 0; k < 3; ++k) used.insert(region.surface.F(t, k));
    EXPECT_EQ(std::vector<int>(used.begin(), used.end()), region.vertices);

    const TriMesh patch = regionPatch(region);
    int components = 0;
    connectedComponents(patch, &components);
    EXPECT_EQ(components, 1) << "the region is not one connected patch";
    EXPECT_NEAR(region.area, surfaceArea(patch), 1e-12 * std::max(1.0, region.area));

    // The loop is the patch's only boundary, in the same orientation.
    const auto loops = boundaryLoops(patch);
    ASSERT_EQ(loops.size(), 1u) << "the region's boundary is not a single loop";
    std::vector<int> expected;
    for (int v : region.boundaryLoop)
        expected.push_back(static_cast<int>(std::lower_bound(region.vertices.begin(), region.vertices.end(), v) -
                                            region.vertices.begin()));
    std::vector<int> got = loops[0];
    ASSERT_EQ(got.size(), expected.size());
    const auto start = std::find(got.begin(), got.end(), expected[0]);
    ASSERT_NE(start, got.end());
    std::rotate(got.begin(), start, got.end());
    EXPECT_EQ(got, expected);
    std::vector<int> sortedLoop = region.boundaryLoop;
    std::sort(sortedLoop.begin(), sortedLoop.end());
    EXPECT_EQ(sortedLoop, region.fixed);
    EXPECT_TRUE(std::adjacent_find(sortedLoop.begin(), sortedLoop.end()) == sortedLoop.end());

    // Both closings are closed manifolds; the double layer starts at zero volume.
    for (Closing c : {Closing::Fan, Closing::DoubleLayer}) {
        const ClosedRegion closed = closeRegion(region, c);
        std::string why;
        EXPECT_TRUE(isClosedManifold(closed.mesh, &why)) << why;
        EXPECT_EQ(closed.toSurface.size(), static_cast<size_t>(closed.mesh.V.rows()));
        EXPECT_EQ(closed.fixed.size() + closed.movable.size(), static_cast<size_t>(closed.mesh.V.rows()));
        for (int i : closed.movable) {
            ASSERT_GE(closed.toSurface[static_cast<size_t>(i)], 0);
            EXPECT_FALSE(std::binary_search(region.fixed.begin(), region.fixed.end(),
                                            closed.toSurface[static_cast<size_t>(i)]));
        }
        if (c == Closing::DoubleLayer) {
            EXPECT_NEAR(signedVolume(closed.mesh), 0.0, 1e-12 * std::max(1.0, region.area));
        }
    }
}

}  // namespace planner::geometry::testing

// The confirmed region as the view draws it (issue 14, defect 8): the overlay carries the
// region's own refined triangles (their area is the region's), and the outline as cut.
#include <gtest/gtest.h>

#include "fake_host.h"
#include "logic/fat_grafting_logic.h"
#include "test_scenes.h"

using namespace planner;
using namespace planner::fat_grafting;
using namespace planner::fat_grafting::test;

TEST(RegionOverlay, CarriesTheRefinedRegionAndItsOutline) {
    FakeHost host;
    FatGraftingLogic logic(host);
    const std::string id = host.add("sphere", sphereDm(3), {{"source", {{"unit", "dm"}, {"scale", 1.0}}}});
    logic.call("select_model", {{"model_id", id}});
    for (const auto& p : capRing(25.0)) logic.call("markers.add", {{"position", positionJson(p)}});
    logic.call("params.set", {{"target_edge_mm", 6.0}, {"gravity", false}});
    logic.call("region.confirm", Json::object());
    const Json ready = host.waitFor("region.ready");
    ASSERT_TRUE(ready.is_object());
    Json overlay;
    for (const Json& e : host.events)
        if (e.value("type", "") == "view.overlay" && e.contains("highlight_mesh")) overlay = e;
    ASSERT_TRUE(overlay.is_object()) << "no overlay with the region's mesh";
    EXPECT_FALSE(overlay.contains("highlight_triangles")) << "rows of the refined surface, not of the stored model";

    const Json& mesh = overlay["highlight_mesh"];
    const Json& v = mesh["vertices"];
    double areaDm2 = 0;
    for (const Json& t : mesh["triangles"]) {
        Vec3 p[3];
        for (int k = 0; k < 3; ++k) p[k] = Vec3(v[t[k].get<int>()][0], v[t[k].get<int>()][1], v[t[k].get<int>()][2]);
        areaDm2 += 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    }
    EXPECT_NEAR(areaDm2 * 100.0, ready["region"]["area_cm2"].get<double>(), 1e-6) << "the drawn region is not the region";
    EXPECT_EQ(ready["region"]["triangles"].get<size_t>(), mesh["triangles"].size());
    // The outline drawn is the curve the region was cut along (more points than the 8 markers).
    EXPECT_GT(overlay["polyline"].size(), 8u);
    EXPECT_EQ(8u, overlay["points"].size());
}

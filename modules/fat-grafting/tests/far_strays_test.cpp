// Far-away strays (issue 12): a vertex 100 m away has its own message, in mm, instead of a
// complaint about the outline.
#include <gtest/gtest.h>

#include "fake_host.h"
#include "logic/far_strays.h"
#include "logic/fat_grafting_logic.h"
#include "test_scenes.h"

using namespace planner;
using namespace planner::fat_grafting;
using namespace planner::fat_grafting::test;

namespace {

// The unit sphere (dm) with the vertex nearest `near` pushed 1000 dm (100 m) out along +x.
TriMesh sphereWithStrayNear(const Vec3& near, int* which = nullptr) {
    TriMesh m = sphereDm(3);
    Eigen::Index best = 0;
    (m.V.rowwise() - near.transpose()).rowwise().squaredNorm().minCoeff(&best);
    m.V.row(best) += Vec3(1000.0, 0, 0).transpose();
    if (which) *which = static_cast<int>(best);
    return m;
}

}  // namespace

TEST(FarStrays, AVertexFarFromTheRestIsFoundAndTheBulkIsNot) {
    int which = -1;
    const TriMesh m = sphereWithStrayNear(Vec3(0, 0, -1), &which);
    const FarStrays s = findFarStrays(m);
    ASSERT_EQ(s.vertices, std::vector<int>{which});
    EXPECT_NEAR(s.bulkRadius, 1.0, 0.05);
    EXPECT_GT(s.farthestDistance, 999.0);
    const std::string message = farStraysMessage(s, 100.0);
    EXPECT_NE(message.find(" mm from the model's centre"), std::string::npos) << message;
    EXPECT_EQ(message.find("model units"), std::string::npos) << message;
    EXPECT_TRUE(findFarStrays(sphereDm(3)).vertices.empty());
    // Unreferenced vertices are not part of the surface.
    TriMesh extra = sphereDm(2);
    extra.V.conservativeResize(extra.V.rows() + 1, 3);
    extra.V.row(extra.V.rows() - 1) << 1000, 0, 0;
    EXPECT_TRUE(findFarStrays(extra).vertices.empty());
}

TEST(FarStrays, AStrayInsideTheOutlineIsNamedNotTheOutline) {
    FakeHost host;
    FatGraftingLogic logic(host);
    const std::string id = host.add("sphere", sphereWithStrayNear(Vec3(0, 0, 1)));
    logic.call("select_model", {{"model_id", id}});
    for (const auto& p : capRing(25.0)) logic.call("markers.add", {{"position", positionJson(p)}});
    logic.call("params.set", {{"target_edge_mm", 6.0}, {"gravity", false}});
    logic.call("region.confirm", Json::object());
    ASSERT_TRUE(host.waitIdle(logic));
    const Json error = host.waitFor("error", 0.0);
    ASSERT_TRUE(error.is_object()) << "the region was built around a 100 m spike";
    const std::string message = error.value("message", "");
    EXPECT_NE(message.find("Far-away stray"), std::string::npos) << message;
    EXPECT_NE(message.find("mm from the model's centre"), std::string::npos) << message;
}

TEST(FarStrays, AStrayElsewhereIsAWarningInTheRegion) {
    FakeHost host;
    FatGraftingLogic logic(host);
    const std::string id = host.add("sphere", sphereWithStrayNear(Vec3(0, 0, -1)));
    logic.call("select_model", {{"model_id", id}});
    for (const auto& p : capRing(25.0)) logic.call("markers.add", {{"position", positionJson(p)}});
    logic.call("params.set", {{"target_edge_mm", 6.0}, {"gravity", false}});
    logic.call("region.confirm", Json::object());
    const Json ready = host.waitFor("region.ready");
    ASSERT_TRUE(ready.is_object());
    const Json warnings = ready["region"].value("warnings", Json::array());
    ASSERT_EQ(warnings.size(), 1u) << ready["region"].dump();
    EXPECT_NE(warnings[0].get<std::string>().find("stray vertex"), std::string::npos);
}

// "C-1 is 71.4876 (model units) from the surface, farther than the allowed 0.05": decimetres.
TEST(MessagesInMm, AMarkerOffTheSurfaceIsSoManyMillimetresAway) {
    FakeHost host;
    FatGraftingLogic logic(host);
    const std::string id = host.add("sphere", sphereDm(3));
    logic.call("select_model", {{"model_id", id}});
    for (const auto& p : capRing(25.0)) logic.call("markers.add", {{"position", positionJson(p * 1.5)}});  // 50 mm out
    logic.call("region.confirm", Json::object());
    ASSERT_TRUE(host.waitIdle(logic));
    const Json error = host.waitFor("error", 0.0);
    ASSERT_TRUE(error.is_object());
    const std::string message = error.value("message", "");
    EXPECT_NE(message.find(" mm from the surface, farther than the allowed 5 mm"), std::string::npos) << message;
    EXPECT_EQ(message.find("model units"), std::string::npos) << message;
}

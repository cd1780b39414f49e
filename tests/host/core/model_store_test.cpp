#include <gtest/gtest.h>

#include <limits>

#include "planner/host/model_store.h"

using namespace planner::host;

namespace {
planner::TriMesh triangle() {
    planner::TriMesh mesh;
    mesh.V.resize(3, 3);
    mesh.V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
    mesh.F.resize(1, 3);
    mesh.F << 0, 1, 2;
    return mesh;
}
}  // namespace

TEST(ModelStore, AddsFindsRemovesAndNotifies) {
    ModelStore store;
    std::vector<std::pair<ModelChange, std::string>> seen;
    store.subscribe([&](ModelChange c, const std::string& id) { seen.emplace_back(c, id); });
    const std::string a = store.add("a", triangle());
    const std::string b = store.add("b", triangle());
    EXPECT_NE(a, b);
    ASSERT_NE(store.find(a), nullptr);
    EXPECT_EQ(store.find(a)->name, "a");
    EXPECT_TRUE(store.remove(a));
    EXPECT_FALSE(store.remove(a));
    EXPECT_EQ(store.ids(), std::vector<std::string>{b});
    ASSERT_EQ(seen.size(), 3u);
    EXPECT_EQ(seen[2].first, ModelChange::Removed);
}

TEST(ModelStore, RefusesBrokenMeshesAndKeepsWhatItHas) {
    ModelStore store;
    store.add("good", triangle());
    planner::TriMesh nan = triangle();
    nan.V(1, 2) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(store.add("nan", nan), std::invalid_argument);
    planner::TriMesh outOfRange = triangle();
    outOfRange.F(0, 2) = 3;
    EXPECT_THROW(store.add("bad index", outOfRange), std::invalid_argument);
    EXPECT_THROW(store.add("empty", planner::TriMesh{}), std::invalid_argument);
    EXPECT_EQ(store.ids().size(), 1u);
}

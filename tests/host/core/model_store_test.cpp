#include <gtest/gtest.h>

#include <limits>

#include "planner/host/model_store.h"
#include "one_triangle.h"

using namespace planner::host;


TEST(ModelStore, AddsFindsRemovesAndNotifies) {
    ModelStore store;
    std::vector<std::pair<ModelChange, std::string>> seen;
    store.subscribe([&](ModelChange c, const std::string& id) { seen.emplace_back(c, id); });
    const std::string a = store.add("a", planner::test::oneTriangle());
    const std::string b = store.add("b", planner::test::oneTriangle());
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
    store.add("good", planner::test::oneTriangle());
    planner::TriMesh nan = planner::test::oneTriangle();
    nan.V(1, 2) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(store.add("nan", nan), std::invalid_argument);
    planner::TriMesh outOfRange = planner::test::oneTriangle();
    outOfRange.F(0, 2) = 3;
    EXPECT_THROW(store.add("bad index", outOfRange), std::invalid_argument);
    EXPECT_THROW(store.add("empty", planner::TriMesh{}), std::invalid_argument);
    EXPECT_EQ(store.ids().size(), 1u);
}

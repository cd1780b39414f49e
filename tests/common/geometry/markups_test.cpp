#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include <unistd.h>

#include "planner/geometry/markups.h"
#include "test_paths.h"

namespace planner::geometry {
namespace {

std::string markup(const std::string& inner) {
    return R"({"markups": [{"type": "ClosedCurve", )" + inner + "}]}";
}

void expectError(const std::string& json, const std::string& part) {
    try {
        parseMarkups(json, "test.mrk.json");
        FAIL() << "no error for " << json;
    } catch (const MarkupsError& e) {
        EXPECT_NE(std::string(e.what()).find("test.mrk.json: "), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
}

TEST(Markups, ParsesSlicerClosedCurveInItsUnit) {
    const Markups m = parseMarkups(
        markup(R"("coordinateUnits": "cm", "controlPoints": [{"label": "A", "position": [1, 2, 3]},
                                                               {"position": [0.5, 0, -1]}])"),
        "x");
    EXPECT_EQ(m.type, "ClosedCurve");
    ASSERT_EQ(m.points.size(), 2u);
    EXPECT_EQ(m.points[0].label, "A");
    EXPECT_EQ(m.points[1].label, "point 2");
    EXPECT_TRUE(m.points[0].positionMm.isApprox(Vec3(10, 20, 30)));
    EXPECT_TRUE(m.points[1].positionMm.isApprox(Vec3(5, 0, -10)));
    // No unit means mm; RAS flips x and y into the file's LPS frame.
    const Markups ras = parseMarkups(
        markup(R"("coordinateSystem": "RAS", "controlPoints": [{"position": [1, 2, 3]}])"), "x");
    EXPECT_TRUE(ras.points[0].positionMm.isApprox(Vec3(-1, -2, 3)));
}

TEST(Markups, ErrorsSayWhatIsWrong) {
    expectError("{not json", "not valid JSON");
    expectError(R"({"markups": []})", "no markup");
    expectError(R"({"something": 1})", "no markup");
    expectError(markup(R"("controlPoints": [])"), "no control points");
    expectError(markup(R"("controlPoints": [{"label": "P", "position": [1, "x", 3]}])"), "\"P\" has a non-numeric");
    expectError(markup(R"("controlPoints": [{"label": "Q", "position": [1, 2]}])"), "\"Q\" has no position");
    expectError(markup(R"("coordinateUnits": "furlong", "controlPoints": [{"position": [1, 2, 3]}])"),
                "unknown coordinateUnits \"furlong\"");
    expectError(markup(R"("coordinateSystem": "XYZ", "controlPoints": [{"position": [1, 2, 3]}])"),
                "unknown coordinateSystem");
    EXPECT_THROW(readMarkups("/nonexistent/dir/none.mrk.json"), MarkupsError);
}

TEST(Markups, WriteThenReadRoundTrips) {
    Markups m;
    m.type = "Fiducial";
    m.points.push_back({"Left cheek", Vec3(12.5, -3.25, 100.125)});
    m.points.push_back({"B", Vec3(0, 0, 0)});
    const std::string path =
        (std::filesystem::temp_directory_path() / ("markups-roundtrip-" + std::to_string(::getpid()) + ".mrk.json"))
            .string();
    writeMarkups(path, m);
    const Markups back = readMarkups(path);
    std::remove(path.c_str());
    EXPECT_EQ(back.type, "Fiducial");
    ASSERT_EQ(back.points.size(), 2u);
    EXPECT_EQ(back.points[0].label, "Left cheek");
    EXPECT_EQ(back.points[0].positionMm, m.points[0].positionMm);
    EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(Markups, TheCheekFixtureReads) {
    const Markups m = readMarkups(test::sourceDir() + "/tests/fixtures/head-left-cheek.mrk.json");
    EXPECT_EQ(m.type, "ClosedCurve");
    ASSERT_EQ(m.points.size(), 10u);
    EXPECT_EQ(m.points[2].label, "cheek-3");
}

}  // namespace
}  // namespace planner::geometry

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

// As Slicer saves a scene's markups together: a point list and two curves in one file.
const char* kThreeMarkups = R"({"markups": [
    {"type": "Fiducial", "name": "landmarks", "controlPoints": [{"label": "nasion", "position": [0, 0, 0]}]},
    {"type": "ClosedCurve", "name": "left cheek", "controlPoints": [{"position": [1, 0, 0]}, {"position": [2, 0, 0]},
                                                                  {"position": [3, 0, 0]}]},
    {"type": "ClosedCurve", "name": "right cheek", "controlPoints": [{"position": [-1, 0, 0]}, {"position": [-2, 0, 0]},
                                                                   {"position": [-3, 0, 0]}]}]})";

TEST(Markups, EveryMarkupOfAFileByNameOrNumberAndAmbiguityIsAnError) {
    EXPECT_EQ(parseMarkups(kThreeMarkups, "x", {"right cheek", 0}).points[0].positionMm, Vec3(-1, 0, 0));
    EXPECT_EQ(parseMarkups(kThreeMarkups, "x", {"", 2}).name, "left cheek");
    EXPECT_EQ(parseMarkups(kThreeMarkups, "x", {"", 1}).type, "Fiducial");
    for (const auto& [choice, part] : std::vector<std::pair<MarkupsChoice, std::string>>{
             {{}, "the file holds 3 markups (1 \"landmarks\" (Fiducial, 1 points), 2 \"left cheek\""},
             {{"nose", 0}, "no markup is named \"nose\""},
             {{"", 4}, "there is no markup number 4"}}) {
        try {
            parseMarkups(kThreeMarkups, "x", choice);
            ADD_FAILURE() << "no error for " << part;
        } catch (const MarkupsError& e) {
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    }
    // One closed curve among point lists is the outline, unambiguously.
    const std::string one = R"({"markups": [{"type": "Fiducial", "controlPoints": [{"position": [0, 0, 0]}]},
        {"type": "ClosedCurve", "name": "c", "controlPoints": [{"position": [1, 2, 3]}]}]})";
    EXPECT_EQ(parseMarkups(one, "x").name, "c");
    // What a user types: a number, unless a markup has that very name.
    const std::string named2 = R"({"markups": [{"type": "ClosedCurve", "name": "a", "controlPoints": [{"position": [1, 2, 3]}]},
        {"type": "ClosedCurve", "name": "b", "controlPoints": [{"position": [1, 2, 3]}]},
        {"type": "Fiducial", "name": "2", "controlPoints": [{"position": [1, 2, 3]}]}]})";
    EXPECT_EQ(parseMarkups(named2, "x", markupsChoiceFrom("2")).name, "2");
    EXPECT_EQ(parseMarkups(named2, "x", markupsChoiceFrom("1")).name, "a");
    EXPECT_EQ(parseMarkups(named2, "x", markupsChoiceFrom("b")).name, "b");
    // Two markups of one name: by number only.
    const std::string twins = R"({"markups": [{"type": "ClosedCurve", "name": "c", "controlPoints": [{"position": [1, 2, 3]}]},
        {"type": "ClosedCurve", "name": "c", "controlPoints": [{"position": [1, 2, 3]}]}]})";
    EXPECT_THROW(parseMarkups(twins, "x", {"c", 0}), MarkupsError);
}

TEST(Markups, UndefinedPointsAreSkippedWithANote) {
    const Markups m = parseMarkups(markup(R"("controlPoints": [{"label": "A", "position": [1, 2, 3]},
        {"label": "B", "position": [0, 0, 0], "positionStatus": "undefined"},
        {"label": "C", "position": [4, 5, 6], "positionStatus": "preview"}])"), "x");
    ASSERT_EQ(m.points.size(), 2u);
    EXPECT_EQ(m.points[1].label, "C");
    ASSERT_EQ(m.notes.size(), 1u);
    EXPECT_NE(m.notes[0].find("\"B\" is skipped"), std::string::npos) << m.notes[0];
    expectError(markup(R"("controlPoints": [{"position": [0, 0, 0], "positionStatus": "undefined"}])"),
                "no control point with a defined position");
}

TEST(Markups, EveryUnitOfTheSchemaIncludingCodedEntries) {
    const auto x = [](const std::string& units) {
        return parseMarkups(markup(R"("coordinateUnits": )" + units + R"(, "controlPoints": [{"position": [1, 0, 0]}])"), "x")
            .points[0]
            .positionMm.x();
    };
    EXPECT_DOUBLE_EQ(x(R"("mm")"), 1.0);
    EXPECT_DOUBLE_EQ(x(R"("um")"), 1e-3);
    EXPECT_DOUBLE_EQ(x(R"(["mm", "UCUM", "millimeter"])"), 1.0);
    EXPECT_DOUBLE_EQ(x(R"(["um", "UCUM", "micrometer"])"), 1e-3);
    expectError(markup(R"("coordinateUnits": ["furlong", "UCUM", "furlong"], "controlPoints": [{"position": [1, 2, 3]}])"),
                "unknown coordinateUnits \"furlong\"");
    expectError(markup(R"("coordinateUnits": 7, "controlPoints": [{"position": [1, 2, 3]}])"), "neither a unit nor");
}

TEST(Markups, NameTypeAndMeasurementsAreWrittenAndReadBack) {
    Markups m;
    m.name = "left cheek";
    m.type = "ClosedCurve";
    m.points = {{"A", Vec3(1, 2, 3)}, {"B", Vec3(4, 5, 6)}, {"C", Vec3(7, 8, 10)}};
    m.measurements.push_back({"area", 12.25, "cm2"});
    const Markups back = parseMarkups(markupsToJson(m), "x");
    EXPECT_EQ(back.name, "left cheek");
    EXPECT_EQ(back.type, "ClosedCurve");
    ASSERT_EQ(back.measurements.size(), 1u);
    EXPECT_EQ(back.measurements[0].name, "area");
    EXPECT_EQ(back.measurements[0].value, 12.25);
    EXPECT_EQ(back.measurements[0].units, "cm2");
}

TEST(Markups, TheCheekFixtureReads) {
    const Markups m = readMarkups(test::sourceDir() + "/tests/fixtures/head-left-cheek.mrk.json");
    EXPECT_EQ(m.type, "ClosedCurve");
    ASSERT_EQ(m.points.size(), 10u);
    EXPECT_EQ(m.points[2].label, "cheek-3");
}

}  // namespace
}  // namespace planner::geometry

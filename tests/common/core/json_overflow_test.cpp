// A marker coordinate of 1e400 (issue 12): the message says which marker and which coordinate,
// not the JSON library's "number overflow".
#include <gtest/gtest.h>

#include "planner/geometry/markups.h"
#include "planner/json_overflow.h"

using namespace planner;

TEST(JsonOverflow, FindsThePathOfTheNumberTooLargeForADouble) {
    const JsonOverflow o = findJsonOverflow(R"({"a": [1, 2, {"b": [0, 1e400]}]})");
    ASSERT_TRUE(o.found);
    EXPECT_EQ(o.path, (std::vector<std::string>{"a", "2", "b", "1"}));
    EXPECT_EQ(o.token, "1e400");
    EXPECT_FALSE(findJsonOverflow(R"({"a": 1e300})").found);
    EXPECT_FALSE(findJsonOverflow("{").found);
}

TEST(JsonOverflow, AMarkerCoordinateOf1e400NamesTheMarkerAndTheCoordinate) {
    const std::string text = R"({"markups": [{"type": "ClosedCurve", "coordinateUnits": "mm", "controlPoints": [
        {"label": "A", "position": [1, 2, 3]}, {"label": "B", "position": [1, 1e400, 3]}]}]})";
    try {
        geometry::parseMarkups(text, "cheek.mrk.json");
        FAIL() << "1e400 was accepted";
    } catch (const std::exception& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("cheek.mrk.json: control point 2 has its y coordinate 1e400"), std::string::npos) << message;
        EXPECT_EQ(message.find("json.exception"), std::string::npos) << message;
    }
}

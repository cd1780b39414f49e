// Strict number parsing (issue 12): what std::stod/stoi accepted silently is refused.
#include <gtest/gtest.h>

#include "planner/parse_number.h"

using namespace planner;

TEST(ParseNumber, DecimalsAreWholeFiniteAndInRange) {
    EXPECT_DOUBLE_EQ(parseDecimal("10", "v", -100, 100), 10.0);
    EXPECT_DOUBLE_EQ(parseDecimal("-2.5e1", "v", -100, 100), -25.0);
    EXPECT_DOUBLE_EQ(parseDecimal(".5", "v", -100, 100), 0.5);
    EXPECT_DOUBLE_EQ(parseDecimal("+5.", "v", -100, 100), 5.0);
    for (const char* bad : {"0x10", "10abc", "inf", "-inf", "nan", "", " 5", "5 ", "1,5", "1e", "e5", ".", "--1", "1e+"})
        EXPECT_THROW(parseDecimal(bad, "v", -1e300, 1e300), NumberError) << bad;
    try {
        parseDecimal("1e400", "--scale", 0, 10);
        FAIL();
    } catch (const NumberError& e) {
        EXPECT_NE(std::string(e.what()).find("--scale is out of range"), std::string::npos) << e.what();
    }
    try {
        parseDecimal("11", "--volume-cm3", -5, 5, "cm³");
        FAIL();
    } catch (const NumberError& e) {
        EXPECT_NE(std::string(e.what()).find("between -5 and 5 cm³"), std::string::npos) << e.what();
    }
}

TEST(ParseNumber, IntegersAreIntegers) {
    EXPECT_EQ(parseInteger("300", "--steps", 1, 1000000), 300);
    EXPECT_EQ(parseInteger("-3", "n", -5, 5), -3);
    for (const char* bad : {"2.9", "1e3", "10abc", "0x10", "", "+", " 1", "99999999999999999999999"})
        EXPECT_THROW(parseInteger(bad, "--steps", 1, 1000000), NumberError) << bad;
    try {
        parseInteger("1000000000000", "--steps", 1, 1000000);
        FAIL();
    } catch (const NumberError& e) {
        EXPECT_NE(std::string(e.what()).find("between 1 and 1000000"), std::string::npos) << e.what();
    }
}

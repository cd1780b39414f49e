// planner-cli's flag parser, on its own (issue 12: strict parsing).
#include <gtest/gtest.h>

#include "cli_args.h"

using planner::cli::parseFlagArgs;

TEST(CliArgs, ValuesSwitchesAndEqualsForms) {
    const auto p = parseFlagArgs({"--model", "a.ply", "--volume-cm3=-5", "--force", "--out", "o", "--scale", "-0.5"});
    ASSERT_TRUE(p.ok) << p.error;
    EXPECT_EQ(p.flags.at("model"), "a.ply");
    EXPECT_EQ(p.flags.at("volume-cm3"), "-5");
    EXPECT_EQ(p.flags.at("force"), "true");
    EXPECT_EQ(p.flags.at("out"), "o");
    EXPECT_EQ(p.flags.at("scale"), "-0.5");
    const auto eq = parseFlagArgs({"--out=--odd=name", "--last"});
    ASSERT_TRUE(eq.ok) << eq.error;
    EXPECT_EQ(eq.flags.at("out"), "--odd=name");
    EXPECT_EQ(eq.flags.at("last"), "true");
}

TEST(CliArgs, ARepeatedFlagIsAnError) {
    for (const auto& args : std::vector<std::vector<std::string>>{{"--steps", "1", "--steps", "2"},
                                                                  {"--steps=1", "--steps", "2"},
                                                                  {"--force", "--force"}}) {
        const auto p = parseFlagArgs(args);
        EXPECT_FALSE(p.ok);
        EXPECT_NE(p.error.find("more than once"), std::string::npos) << p.error;
    }
}

TEST(CliArgs, MalformedArgumentsAreNamed) {
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"stray"}, {"--"}, {"--=1"}, {"--out="}, {"--Out", "x"}, {"-x", "1"}, {"--a b", "1"}, {"--x-", "1"}}) {
        const auto p = parseFlagArgs(args);
        EXPECT_FALSE(p.ok) << args[0];
        EXPECT_FALSE(p.error.empty());
    }
    EXPECT_TRUE(parseFlagArgs({}).ok);
}

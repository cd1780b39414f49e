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

// planner-cli's own --timeout-s is taken out before the module's flags are parsed.
TEST(CliArgs, AHostFlagIsTakenOutOfTheModulesFlags) {
    using planner::cli::takeHostFlag;
    const auto spaced = takeHostFlag({"--model", "a.ply", "--timeout-s", "60", "--force"}, "timeout-s");
    ASSERT_TRUE(spaced.ok) << spaced.error;
    EXPECT_EQ(spaced.value, "60");
    EXPECT_EQ(spaced.rest, (std::vector<std::string>{"--model", "a.ply", "--force"}));
    const auto inlined = takeHostFlag({"--timeout-s=5", "--out", "o"}, "timeout-s");
    ASSERT_TRUE(inlined.ok) << inlined.error;
    EXPECT_EQ(inlined.value, "5");
    EXPECT_EQ(inlined.rest, (std::vector<std::string>{"--out", "o"}));
    const auto absent = takeHostFlag({"--timeout-sx", "1", "--out=--timeout-s"}, "timeout-s");
    ASSERT_TRUE(absent.ok) << absent.error;
    EXPECT_TRUE(absent.value.empty());
    EXPECT_EQ(absent.rest.size(), 3u);
    for (const auto& bad : std::vector<std::vector<std::string>>{
             {"--timeout-s", "1", "--timeout-s=2"}, {"--timeout-s"}, {"--timeout-s", "--force"}, {"--timeout-s="}}) {
        const auto p = takeHostFlag(bad, "timeout-s");
        EXPECT_FALSE(p.ok) << bad.size();
        EXPECT_NE(p.error.find("--timeout-s"), std::string::npos) << p.error;
    }
}

// Seen writing the argument fuzzer's read-back check: `--out ""` was accepted with an empty value,
// while `--out=` is refused.
TEST(CliArgs, AnEmptyValueIsRefusedInBothForms) {
    for (const auto& args : std::vector<std::vector<std::string>>{{"--out", ""}, {"--out="}, {"--force", "--out", ""}}) {
        const auto p = parseFlagArgs(args);
        EXPECT_FALSE(p.ok);
        EXPECT_NE(p.error.find("--out"), std::string::npos) << p.error;
    }
}

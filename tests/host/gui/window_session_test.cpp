// Issue 14, defect 7, in the real window driven by xdotool (under xvfb-run): the title names the
// session and marks unsaved work, quitting with unsaved work asks, deleting a model asks, and
// switching modules keeps the markers. Each test costs a few seconds.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "required.h"
#include "session_file.h"
#include "test_paths.h"
#include "window_steps.h"
#include "xdo_window.h"

using namespace planner;

namespace {

std::filesystem::path outDir() { return test::windowTestDir(); }

class WindowSession : public ::testing::Test {
protected:
    void SetUp() override {
        PLANNER_TEST_NEEDS(std::getenv("DISPLAY"), "no X display (run under xvfb-run)");
        PLANNER_TEST_NEEDS(test::haveXdotool(), "xdotool is not installed (scripts/install-deps.sh)");
    }
    const std::string planner = std::getenv("PLANNER_TEST_PLANNER") ? std::getenv("PLANNER_TEST_PLANNER")
                                                                   : PLANNER_BIN_DIR "/planner";
    std::vector<std::string> phantom{"--model", test::phantomHead(), "--units", "mm"};
};

bool stillRunning(test::PlannerProcess& p) { return p.waitExit(1) == -1; }

}  // namespace

TEST_F(WindowSession, TitleMarksUnsavedWorkAndQuitAsksFirst) {
    const auto log = (outDir() / "quit.log").string();
    test::PlannerProcess p(planner, phantom, outDir() / "config-quit", log);
    ASSERT_TRUE(p.started());
    // A model opened and never saved: "untitled" with the star.
    const std::string window = test::waitForWindow("^Surgery Planner.*untitled\\*$");
    ASSERT_FALSE(window.empty()) << "the title does not say the session is unsaved; see " << log;

    test::focus(window);
    test::xdo("key --delay 50 ctrl+q");
    const std::string ask = test::waitForWindow("^Unsaved changes$", 10);
    ASSERT_FALSE(ask.empty()) << "quitting with unsaved work did not ask";
    test::screenshot((outDir() / "quit-asks.png").string());
    test::focus(ask);
    test::xdo("key Escape");  // Cancel
    EXPECT_TRUE(stillRunning(p)) << "Cancel quit anyway";

    const auto saved = (outDir() / "cheek.planner").string();
    ASSERT_TRUE(test::saveSessionByKeys(window, saved));
    EXPECT_FALSE(test::waitForWindow("^Surgery Planner.*cheek\\.planner$", 10).empty())
        << "after saving, the title does not name the file without the star";

    test::focus(window);
    test::xdo("key --delay 50 ctrl+q");  // nothing unsaved: quits without asking
    EXPECT_EQ(0, p.waitExit(10)) << "a saved session did not quit at once; see " << log;
}

TEST_F(WindowSession, DeletingAModelAsksFirst) {
    const auto log = (outDir() / "delete.log").string();
    test::PlannerProcess p(planner, phantom, outDir() / "config-delete", log);
    ASSERT_TRUE(p.started());
    const std::string window = test::waitForWindow("^Surgery Planner");
    ASSERT_FALSE(window.empty());
    test::focus(window);
    // The model list's first row (the window is 1280 x 800 at the origin: no window manager). On a
    // busy machine the window shows before the model is in the list: a click on the empty list
    // selects nothing and Delete does nothing, so it is tried again.
    auto pressDelete = [&] {
        for (int attempt = 0; attempt < 6; ++attempt) {
            test::xdo("mousemove 90 104 click 1");
            test::xdo("key --delay 50 Delete");
            const std::string dialog = test::waitForWindow("^Delete model$", 3);
            if (!dialog.empty()) return dialog;
        }
        return std::string();
    };
    std::string ask = pressDelete();
    ASSERT_FALSE(ask.empty()) << "Delete removed the model without asking (or did nothing)";
    test::screenshot((outDir() / "delete-asks.png").string());
    test::focus(ask);
    test::xdo("key Escape");  // No
    const auto kept = (outDir() / "kept.planner").string();
    ASSERT_TRUE(test::saveSessionByKeys(window, kept));
    EXPECT_EQ(1u, session::loadSession(kept).models.size()) << "No deleted the model";

    ask = pressDelete();
    ASSERT_FALSE(ask.empty());
    test::focus(ask);
    test::xdo("key --delay 50 alt+y");  // Yes
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const auto gone = (outDir() / "gone.planner").string();
    ASSERT_TRUE(test::saveSessionByKeys(window, gone));
    EXPECT_EQ(0u, session::loadSession(gone).models.size()) << "Yes kept the model";
}

// The markers of fat grafting survive a visit to another module (the view-demo fixture).
TEST_F(WindowSession, SwitchingModulesKeepsTheMarkers) {
    PLANNER_TEST_NEEDS(std::filesystem::exists(PLANNER_BIN_DIR "/modules/libfat-grafting.so"), "no fat-grafting module");
    const auto script = (outDir() / "markers.json").string();
    std::ofstream(script) << R"({"module": "fat-grafting", "steps": [{"call": "select_model", "args": {"model_id": "m1"}},
        {"call": "markers.load", "args": {"path": ")" << PLANNER_SOURCE_DIR << R"(/resources/models/phantom-left-cheek.mrk.json"}, "print": true}]})";
    // The fixture module beside the real ones: the Modules menu lists both.
    ::setenv("PLANNER_MODULE_PATH", PLANNER_GUI_FIXTURE_MODULE_DIR, 1);
    auto args = phantom;
    args.insert(args.end(), {"--script", script});
    const auto log = (outDir() / "switch.log").string();
    test::PlannerProcess p(planner, args, outDir() / "config-switch", log);
    ::unsetenv("PLANNER_MODULE_PATH");
    ASSERT_TRUE(p.started());
    const std::string window = test::waitForWindow("^Surgery Planner");
    ASSERT_FALSE(window.empty());
    ASSERT_TRUE(test::waitForLog(log, "\"markers\"")) << "the script did not load the markers; see " << log;
    const auto before = (outDir() / "before-switch.planner").string();
    ASSERT_TRUE(test::saveSessionByKeys(window, before));
    const size_t markers = session::loadSession(before).moduleState.value("markers", Json::array()).size();
    ASSERT_GT(markers, 2u);

    // Modules > View demo, then Modules > Fat grafting (keyboard: the menu opens on its first item;
    // the modules folder's libraries come by name, then the fixture's view-demo, last).
    int ahead = 0;
    for (const auto& entry : std::filesystem::directory_iterator(PLANNER_BIN_DIR "/modules")) {
        const std::string name = entry.path().filename().string();
        ahead += entry.path().extension() == ".so" && name < "libfat-grafting.so";
    }
    test::focus(window);
    test::xdo("key --delay 150 alt+m End Return");
    std::this_thread::sleep_for(std::chrono::milliseconds(800));
    test::screenshot((outDir() / "switched-away.png").string());
    const auto away = (outDir() / "away.planner").string();
    ASSERT_TRUE(test::saveSessionByKeys(window, away));
    ASSERT_NE("fat-grafting", session::loadSession(away).activeModule) << "did not switch away; see switched-away.png";
    test::focus(window);
    std::string back = "key --delay 150 alt+m";
    for (int i = 0; i < ahead; ++i) back += " Down";
    test::xdo(back + " Return");
    std::this_thread::sleep_for(std::chrono::milliseconds(800));
    test::screenshot((outDir() / "switched-back.png").string());
    const auto after = (outDir() / "after-switch.planner").string();
    ASSERT_TRUE(test::saveSessionByKeys(window, after));
    const session::Session s = session::loadSession(after);
    EXPECT_EQ("fat-grafting", s.activeModule) << "not back in fat grafting; see " << (outDir() / "switched-back.png");
    EXPECT_EQ(markers, s.moduleState.value("markers", Json::array()).size()) << "switching modules dropped the markers";
}

// A reopened session with a result is not "unsaved" once the module has restored its result:
// the title names the file without the star, and quitting does not ask.
TEST_F(WindowSession, AReopenedSessionWithItsResultIsClean) {
    PLANNER_TEST_NEEDS(std::filesystem::exists(PLANNER_BIN_DIR "/modules/libfat-grafting.so"), "no fat-grafting module");
    const auto script = (outDir() / "result-run.json").string();
    std::ofstream(script) << R"({"module": "fat-grafting", "steps": [{"call": "select_model", "args": {"model_id": "m1"}},
        {"call": "markers.load", "args": {"path": ")" << PLANNER_SOURCE_DIR << R"(/resources/models/phantom-left-cheek.mrk.json"}},
        {"call": "params.set", "args": {"target_edge_mm": 3}}, {"call": "region.confirm", "args": {}},
        {"wait_for": "region.ready", "timeout_s": 120, "fail_on": ["error"]},
        {"call": "simulate.start", "args": {"volume_cm3": 4}}, {"wait_for": "completed", "timeout_s": 120, "fail_on": ["error"]}]})";
    const auto saved = (outDir() / "with-result.planner").string();
    auto args = phantom;
    args.insert(args.end(), {"--script", script, "--save-session", saved});
    {
        test::PlannerProcess batch(planner, args, outDir() / "config-reopen", (outDir() / "reopen-batch.log").string());
        ASSERT_EQ(0, batch.waitExit(120)) << "see " << (outDir() / "reopen-batch.log");
    }
    const auto log = (outDir() / "reopen.log").string();
    test::PlannerProcess p(planner, {"--session", saved}, outDir() / "config-reopen", log);
    const std::string window = test::waitForWindow("^Surgery Planner.*with-result\\.planner$", 30);
    ASSERT_FALSE(window.empty()) << "the reopened session's title is not clean; see " << log;
    std::this_thread::sleep_for(std::chrono::seconds(2));  // the result's restore has had its time
    EXPECT_FALSE(test::waitForWindow("^Surgery Planner.*with-result\\.planner$", 5).empty())
        << "the restored result made the session look unsaved";
    test::focus(window);
    test::xdo("key --delay 50 ctrl+q");
    EXPECT_EQ(0, p.waitExit(10)) << "quitting a clean reopened session asked or hung; see " << log;
}

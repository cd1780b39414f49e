// Batch screenshots of the real `planner` window (under xvfb-run): the model is drawn, and a
// module's markers, outline, per-vertex colours and its panel (which reached the module
// through the bridge) all show up in the PNG. Checks pixels, not just that a file exists.
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <unistd.h>

#include <QImage>
#include <gtest/gtest.h>

#include "session_file.h"
#include "test_paths.h"

namespace {

std::filesystem::path outDir() {
    auto dir = std::filesystem::temp_directory_path() / ("planner-screenshot-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir;
}

std::string headModel() { return planner::test::sharedHeadScan().value_or(planner::test::phantomHead()); }

int runPlanner(const std::string& args) {
    const std::string command = "env PLANNER_MODULE_PATH=" PLANNER_GUI_FIXTURE_MODULE_DIR " " PLANNER_BIN_DIR
                                "/planner " + args + " > " + (outDir() / "planner.log").string() + " 2>&1";
    return std::system(command.c_str());
}

// Pixels of `image` inside [x0,x1)×[y0,y1) (fractions of the size) for which `test` holds.
int count(const QImage& image, double x0, double x1, double y0, double y1, const std::function<bool(QColor)>& test) {
    int n = 0;
    for (int y = int(y0 * image.height()); y < int(y1 * image.height()); ++y)
        for (int x = int(x0 * image.width()); x < int(x1 * image.width()); ++x)
            if (test(image.pixelColor(x, y))) ++n;
    return n;
}

bool skin(QColor c) { return c.red() > 120 && c.red() > c.blue() + 40; }  // the background is blue-grey

class Screenshot : public ::testing::Test {
protected:
    void SetUp() override {
        if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no X display (run under xvfb-run)";
    }
};

}  // namespace

TEST_F(Screenshot, ShowsTheLoadedModelInTheView) {
    const auto withModel = (outDir() / "model.png").string();
    ASSERT_EQ(0, runPlanner("--model " + headModel() + " --units dm --screenshot " + withModel));
    const QImage image(QString::fromStdString(withModel));
    ASSERT_FALSE(image.isNull());
    EXPECT_GE(image.width(), 800);
    // The view is the middle of the window (model list left, no panel without a module).
    const int modelPixels = count(image, 0.25, 0.95, 0.1, 0.9, skin);
    EXPECT_GT(modelPixels, 20000) << "the model is not visible in " << withModel;

    const auto empty = (outDir() / "empty.png").string();
    ASSERT_EQ(0, runPlanner("--screenshot " + empty));
    EXPECT_LT(count(QImage(QString::fromStdString(empty)), 0.25, 0.95, 0.1, 0.9, skin), 100)
        << "an empty view has model-coloured pixels: the check above proves nothing";
}

TEST_F(Screenshot, ShowsModuleOverlaysScalarsAndPanel) {
    const auto script = (outDir() / "decorate.json").string();
    std::ofstream(script) << R"({"module": "view-demo", "steps": [
        {"call": "decorate", "args": {"model_id": "m1"}},
        {"wait_for": "completed", "timeout_s": 60}]})";
    const auto shot = (outDir() / "decorated.png").string();
    ASSERT_EQ(0, runPlanner("--model " + headModel() + " --units dm --script " + script + " --screenshot " + shot));
    const QImage image(QString::fromStdString(shot));
    ASSERT_FALSE(image.isNull());

    // Markers: saturated blue spheres; outline: bright green tube; scalars: the colour map's
    // red and green on the model; the panel: its green header and the magenta bar it shows
    // only after planner.call("state") came back through the bridge.
    auto blue = [](QColor c) { return c.blue() > 180 && c.red() < 90 && c.blue() > c.green() + 60; };
    auto mapRed = [](QColor c) { return c.red() > 200 && c.green() < 90 && c.blue() < 60; };
    auto mapGreen = [](QColor c) { return c.green() > 150 && c.red() < 120 && c.blue() < 80; };
    auto header = [](QColor c) { return std::abs(c.red() - 31) < 12 && std::abs(c.green() - 157) < 12 && std::abs(c.blue() - 85) < 12; };
    auto magenta = [](QColor c) { return std::abs(c.red() - 208) < 12 && std::abs(c.green() - 48) < 12 && std::abs(c.blue() - 138) < 12; };
    EXPECT_GT(count(image, 0.2, 0.72, 0.05, 0.95, blue), 200) << "no markers in " << shot;
    EXPECT_GT(count(image, 0.2, 0.72, 0.05, 0.95, mapRed), 500) << "no scalar colours in " << shot;
    EXPECT_GT(count(image, 0.2, 0.72, 0.05, 0.95, mapGreen), 500) << "no scalar colours in " << shot;
    EXPECT_GT(count(image, 0.65, 1.0, 0.0, 0.5, header), 5000) << "no panel in " << shot;
    EXPECT_GT(count(image, 0.65, 1.0, 0.0, 0.5, magenta), 2000) << "the panel never got its state through the bridge";
}

// Save from the window → quit → load in a new window → save again: the same models bit for
// bit, the same metadata, and the module's markers restored (drawn again from session.load).
TEST_F(Screenshot, SessionSaveQuitLoadGivesTheSameModelsAndMarkers) {
    const auto script = (outDir() / "decorate2.json").string();
    std::ofstream(script) << R"({"module": "view-demo", "steps": [
        {"call": "decorate", "args": {"model_id": "m1"}}, {"wait_for": "completed", "timeout_s": 60}]})";
    const auto first = (outDir() / "first.planner").string();
    const auto second = (outDir() / "second.planner").string();
    ASSERT_EQ(0, runPlanner("--model " + headModel() + " --units dm --script " + script + " --save-session " + first));
    const auto shot = (outDir() / "restored.png").string();
    ASSERT_EQ(0, runPlanner("--session " + first + " --save-session " + second + " --screenshot " + shot));

    const auto a = planner::session::loadSession(first);
    const auto b = planner::session::loadSession(second);
    ASSERT_EQ(1u, a.models.size());
    ASSERT_EQ(a.models.size(), b.models.size());
    const auto& va = a.models[0].mesh.V;
    const auto& vb = b.models[0].mesh.V;
    ASSERT_EQ(va.rows(), vb.rows());
    EXPECT_EQ(0, std::memcmp(va.data(), vb.data(), sizeof(double) * size_t(va.size())));
    EXPECT_TRUE(a.models[0].mesh.F == b.models[0].mesh.F);
    EXPECT_EQ(a.models[0].metadata, b.models[0].metadata);
    EXPECT_EQ("view-demo", b.activeModule);
    EXPECT_EQ(4u, b.moduleState.value("markers", planner::Json::array()).size());
    EXPECT_EQ(a.moduleState, b.moduleState);

    auto blue = [](QColor c) { return c.blue() > 180 && c.red() < 90 && c.blue() > c.green() + 60; };
    const QImage image(QString::fromStdString(shot));
    EXPECT_GT(count(image, 0.2, 0.72, 0.05, 0.95, blue), 200) << "the restored markers are not drawn in " << shot;
    EXPECT_GT(count(image, 0.2, 0.72, 0.05, 0.95, skin), 5000) << "the restored model is not drawn in " << shot;
}

// Picking in the real 3D view (under xvfb-run): a QTest mouse click on the VTK widget over the
// model's surface reaches the real fat-grafting module as its markers.add command, with a point
// on the surface under the cursor. The view, the store and the module are the app's own classes.
#include <cstdlib>
#include <filesystem>
#include <memory>

#include <QApplication>
#include <QImage>
#include <QSurfaceFormat>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <gtest/gtest.h>

#include "active_module.h"
#include "model_view.h"
#include "required.h"
#include "planner/host/script_runner.h"
#include "qt_main_thread_queue.h"
#include "test_paths.h"

using namespace planner;

namespace {

void pump(int ms) {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < ms) QApplication::processEvents(QEventLoop::AllEvents, 20);
}

class Pick : public ::testing::Test {
protected:
    void SetUp() override {
        PLANNER_TEST_NEEDS(std::getenv("DISPLAY"), "no X display (run under xvfb-run)");
        PLANNER_TEST_NEEDS(std::filesystem::exists(kModule), "the fat-grafting module is not built");
    }
    const std::string kModule = PLANNER_BIN_DIR "/modules/libfat-grafting.so";
};

}  // namespace

TEST_F(Pick, ClickOnTheSurfaceAddsAMarkerThroughTheModule) {
    app::QtMainThreadQueue mainThread;
    host::ModelStore store;
    app::ActiveModule module(store, mainThread);
    module.activate(kModule);
    app::ModelView view(store);
    view.resize(600, 600);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    // What MainWindow wires: store changes and the module's view.* events to the view.
    const int storeToken = store.subscribe([&view](host::ModelChange, const std::string& id) { view.syncModel(id); });
    module.subscribe([&view](const Json& e) { view.handleViewEvent(e); });
    // And the view's requests: the module's command, by name.
    QObject::connect(&view, &app::ModelView::commandRequested, [&module](const QString& command, const QString& args) {
        module.call(command.toStdString(), Json::parse(args.toStdString()));
    });

    // The phantom in mm, facing the camera (+z towards the viewer, +y up, +x to the right).
    const std::string id = host::loadModelFile(store, test::phantomHead(), "mm", 1.0);
    ASSERT_TRUE(module.call("select_model", {{"model_id", id}}).value("ok", false));
    pump(300);  // the module's view.pick reaches the view
    ASSERT_TRUE(view.pickModeActive());
    view.render();
    pump(200);

    auto* widget = view.findChild<QVTKOpenGLNativeWidget*>();
    ASSERT_NE(widget, nullptr);
    const QPoint centre(widget->width() / 2, widget->height() / 2);
    const QPoint right = centre + QPoint(widget->width() / 8, 0);
    const QPoint up = centre - QPoint(0, widget->height() / 8);
    for (const QPoint& at : {centre, right, up}) {
        QTest::mouseClick(widget, Qt::LeftButton, Qt::NoModifier, at);
        pump(100);
    }
    const Json state = module.call("state", {})["result"];
    const Json markers = state.value("markers", Json::array());
    ASSERT_EQ(markers.size(), 3u) << state.dump();

    // Each marker lies on the front of the head (z > 0, within the snap tolerance of the
    // surface the module checks later) and where the click was: right is +x, up is +y.
    const TriMesh& mesh = store.find(id)->mesh;
    auto nearestVertexMm = [&mesh](const Vec3& p) {
        double best = 1e300;
        for (Eigen::Index i = 0; i < mesh.vertexCount(); ++i) best = std::min(best, (mesh.V.row(i).transpose() - p).norm());
        return best * 100.0;
    };
    std::vector<Vec3> p;
    for (const Json& m : markers) p.emplace_back(m["position"][0], m["position"][1], m["position"][2]);
    for (const Vec3& q : p) {
        EXPECT_GT(q.z(), 0.3) << "a marker behind the face: " << q.transpose();
        EXPECT_LT(nearestVertexMm(q), 6.0) << "a marker off the surface: " << q.transpose();
    }
    EXPECT_GT(p[1].x() - p[0].x(), 0.05) << "a click right of the centre is not at +x";
    EXPECT_NEAR(p[1].y(), p[0].y(), 0.03);
    EXPECT_GT(p[2].y() - p[0].y(), 0.05) << "a click above the centre is not at +y";
    EXPECT_NEAR(p[2].x(), p[0].x(), 0.03);

    // And the markers are drawn where the clicks were (the view's marker blue at each spot).
    pump(200);
    view.render();
    const QImage shot = widget->grabFramebuffer();
    const std::string png = (std::filesystem::temp_directory_path() / "planner-pick-test.png").string();
    shot.save(QString::fromStdString(png));
    const double ratio = shot.width() / double(widget->width());
    for (const QPoint& at : {centre, right, up}) {
        int blue = 0;
        for (int dy = -6; dy <= 6; ++dy)
            for (int dx = -6; dx <= 6; ++dx) {
                const QColor c = shot.pixelColor(int((at.x() + dx) * ratio), int((at.y() + dy) * ratio));
                if (c.blue() > 150 && c.red() < 90 && c.blue() > c.green() + 40) ++blue;
            }
        EXPECT_GT(blue, 20) << "no marker drawn at (" << at.x() << ", " << at.y() << ") in " << png;
    }

    // Undo through the module: the view's markers follow (one fewer).
    ASSERT_TRUE(module.call("markers.undo", {}).value("ok", false));
    EXPECT_EQ(module.call("state", {})["result"]["markers"].size(), 2u);
    module.deactivate();
    store.unsubscribe(storeToken);
}

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    if (!std::getenv("DISPLAY")) return RUN_ALL_TESTS();  // every test skips (fails where all must run)
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication app(argc, argv);
    return RUN_ALL_TESTS();
}

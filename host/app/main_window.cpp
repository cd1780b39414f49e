#include "main_window.h"

#include <filesystem>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QWebChannel>
#include <QWebEnginePage>
#include <QWebEngineProfile>
#include <QWebEngineView>

#include "model_import.h"
#include "model_list_widget.h"
#include "model_view.h"
#include "panel_scheme_handler.h"
#include "session_file.h"
#include "session_io.h"
#include "unit_scale_dialog.h"

namespace planner::app {

namespace {

const QStringList kUnitNames{"mm", "cm", "dm", "m"};

}  // namespace

MainWindow::MainWindow(host::ModelStore& store, ActiveModule& module, PanelBridge& bridge,
                       std::vector<ModuleChoice> modules, QWidget* parent)
    : QMainWindow(parent),
      store_(store),
      module_(module),
      bridge_(bridge),
      modules_(std::move(modules)),
      list_(new ModelListWidget(store, this)),
      view_(new ModelView(store, this)),
      panelDock_(new QDockWidget(tr("Module"), this)),
      panel_(new QWebEngineView(panelDock_)),
      channel_(new QWebChannel(this)),
      scheme_(new PanelSchemeHandler(files_, this)) {
    setWindowTitle(tr("Surgery Planner"));
    setCentralWidget(view_);

    auto* listDock = new QDockWidget(tr("Models"), this);
    listDock->setObjectName("models");
    listDock->setWidget(list_);
    addDockWidget(Qt::LeftDockWidgetArea, listDock);

    panelDock_->setObjectName("panel");
    panelDock_->setWidget(panel_);
    panelDock_->setMinimumWidth(380);
    addDockWidget(Qt::RightDockWidgetArea, panelDock_);
    panelDock_->hide();

    channel_->registerObject(QStringLiteral("bridge"), &bridge_);
    panel_->page()->setWebChannel(channel_);
    QWebEngineProfile::defaultProfile()->installUrlSchemeHandler("planner", scheme_);
    connect(panel_, &QWebEngineView::loadFinished, this, [this](bool ok) {
        panelLoaded_ = true;
        if (!ok) statusBar()->showMessage(tr("The module's panel did not load"), 8000);
    });

    connect(view_, &ModelView::commandRequested, this, &MainWindow::runViewCommand);
    connect(view_, &ModelView::statusMessage, this, [this](const QString& text) { statusBar()->showMessage(text, 6000); });
    connect(list_, &ModelListWidget::exportRequested, this, &MainWindow::exportModelDialog);

    storeToken_ = store_.subscribe([this](host::ModelChange, const std::string& id) { onStoreChange(id); });
    moduleToken_ = module_.subscribe([this](const Json& event) { onModuleEvent(event); });
    for (const std::string& id : store_.ids()) onStoreChange(id);

    buildMenus();
    statusBar()->showMessage(tr("Left drag rotates, middle drag pans, the wheel zooms, r resets the view"));
}

MainWindow::~MainWindow() {
    store_.unsubscribe(storeToken_);
    module_.unsubscribe(moduleToken_);
    QWebEngineProfile::defaultProfile()->removeUrlSchemeHandler(scheme_);
}

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open model…"), this, &MainWindow::openModelDialog, QKeySequence::Open);
    file->addAction(tr("&Export model…"), this, [this] {
        const std::string id = list_->currentModelId();
        if (!id.empty()) exportModelDialog(QString::fromStdString(id));
    });
    file->addSeparator();
    file->addAction(tr("Open &session…"), this, &MainWindow::openSessionDialog);
    file->addAction(tr("&Save session…"), this, &MainWindow::saveSessionDialog, QKeySequence::Save);
    file->addSeparator();
    file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);

    modulesMenu_ = menuBar()->addMenu(tr("&Modules"));
    rebuildModulesMenu();

    QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
    viewMenu->addAction(tr("&Reset camera"), this, [this] { view_->resetCamera(); view_->render(); });
    viewMenu->addAction(tr("&Single view, no overlays"), this, [this] {
        // The module may still be waiting for markers: clicks keep placing them.
        view_->resetViewState(true);
        statusBar()->showMessage(view_->pickModeActive()
                                     ? tr("Single view: overlays hidden until the module draws them again; a click on "
                                          "the model still places a marker")
                                     : tr("Single view, no overlays"),
                                 10000);
    });
    viewMenu->addAction(panelDock_->toggleViewAction());
}

void MainWindow::rebuildModulesMenu() {
    modulesMenu_->clear();
    if (modules_.empty()) {
        QAction* none = modulesMenu_->addAction(tr("(no modules found)"));
        none->setEnabled(false);
    }
    for (const ModuleChoice& m : modules_) {
        const QString name = QString::fromStdString(m.ok ? m.descriptor.name + " " + m.descriptor.version
                                                         : std::filesystem::path(m.path).filename().string());
        QAction* action = modulesMenu_->addAction(m.ok ? name : name + tr(" — refused: ") + QString::fromStdString(m.message));
        action->setToolTip(QString::fromStdString(m.ok ? m.descriptor.description : m.message));
        action->setEnabled(m.ok);
        action->setCheckable(m.ok);
        action->setChecked(m.ok && m.descriptor.id == module_.id());
        if (m.ok) {
            const std::string id = m.descriptor.id;
            connect(action, &QAction::triggered, this, [this, id] {
                try {
                    activateModule(id);
                } catch (const std::exception& e) {
                    showError(tr("Module"), QString::fromStdString(e.what()));
                }
            });
        }
    }
    modulesMenu_->setToolTipsVisible(true);
}

void MainWindow::activateModule(const std::string& moduleId) {
    const ModuleChoice* choice = nullptr;
    for (const ModuleChoice& m : modules_)
        if (m.descriptor.id == moduleId || (!m.ok && m.path.find(moduleId) != std::string::npos)) {
            choice = &m;
            if (m.ok) break;
        }
    if (!choice) throw std::runtime_error("no module '" + moduleId + "' in the module search path");
    if (!choice->ok) throw std::runtime_error("the module '" + moduleId + "' was refused: " + choice->message);
    view_->resetViewState();
    module_.activate(choice->path);
    rebuildModulesMenu();
    showPanel();
}

void MainWindow::showPanel() {
    const std::string dir = module_.panelDir();
    panelLoaded_ = false;
    if (dir.empty()) {
        panel_->setHtml(tr("<p style='font-family:sans-serif'>This module has no panel.</p>"));
    } else {
        files_.setModulePanel(QString::fromStdString(module_.id()), QString::fromStdString(dir));
        panel_->load(panelUrl(QString::fromStdString(module_.id())));
    }
    panelDock_->setWindowTitle(QString::fromStdString(module_.instance() ? module_.instance()->descriptor().name : "Module"));
    panelDock_->show();
}

bool MainWindow::waitForPanel(int timeoutMs) {
    QElapsedTimer timer;
    timer.start();
    while (!panelLoaded_ && timer.elapsed() < timeoutMs) QApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
    return panelLoaded_;
}

void MainWindow::onStoreChange(const std::string& id) {
    list_->syncModel(id);
    view_->syncModel(id);
}

void MainWindow::onModuleEvent(const Json& event) {
    const std::string type = event.value("type", "");
    if (type.rfind("view.", 0) == 0) view_->handleViewEvent(event);
    else if (type == "error") statusBar()->showMessage(QString::fromStdString(event.value("message", "error")), 10000);
}

void MainWindow::runViewCommand(const QString& command, const QString& argsJson) {
    const Json reply = bridge_.callJson(command.toStdString(), Json::parse(argsJson.toStdString()));
    if (!reply.value("ok", false))
        statusBar()->showMessage(command + ": " + QString::fromStdString(reply.value("error", std::string("failed"))), 10000);
}

std::optional<std::string> MainWindow::importFile(const std::string& path, std::optional<LengthUnit> unit, double scale,
                                                  bool mayAsk) {
    AskUnit ask = [this, mayAsk](const std::string& file, double extentUnits) -> std::optional<UnitAndScale> {
        if (!mayAsk) return UnitAndScale{LengthUnit::Decimetre, 1.0};
        return askUnitAndScale(this, std::filesystem::path(file).filename().string(),
                               extentUnits > 0 ? std::optional<double>(extentUnits) : std::nullopt);
    };
    auto id = importModel(store_, path, unit, scale, ask);
    if (id) {
        view_->resetCamera();
        view_->render();
        if (const host::StoredModel* m = store_.find(*id); m && m->mesh.V.rows() > 0) {
            const Eigen::RowVector3d size = m->mesh.V.colwise().maxCoeff() - m->mesh.V.colwise().minCoeff();
            statusBar()->showMessage(tr("Opened %1: %2 × %3 × %4 mm")
                                         .arg(QString::fromStdString(m->name))
                                         .arg(size.x() * 100, 0, 'f', 0)
                                         .arg(size.y() * 100, 0, 'f', 0)
                                         .arg(size.z() * 100, 0, 'f', 0), 15000);
        }
    }
    return id;
}

void MainWindow::openModelDialog() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open model"), QString(),
                                                      tr("Meshes (*.ply *.stl *.obj *.gltf *.glb);;All files (*)"));
    if (path.isEmpty()) return;
    try {
        importFile(path.toStdString(), std::nullopt, 1.0, true);
    } catch (const std::exception& e) {
        showError(tr("Open model"), QString::fromStdString(e.what()));
    }
}

void MainWindow::exportModelDialog(const QString& modelId) {
    const host::StoredModel* model = store_.find(modelId.toStdString());
    if (!model) return;
    const QString path = QFileDialog::getSaveFileName(this, tr("Export model"), QString::fromStdString(model->name) + ".ply",
                                                      tr("PLY (*.ply);;STL (*.stl);;OBJ (*.obj)"));
    if (path.isEmpty()) return;
    bool ok = false;
    const QString unit = QInputDialog::getItem(this, tr("Unit"), tr("Write coordinates in:"), kUnitNames, 0, false, &ok);
    if (!ok) return;
    try {
        model = store_.find(modelId.toStdString());
        if (model) exportModel(*model, path.toStdString(), *parseLengthUnit(unit.toStdString()));
        statusBar()->showMessage(tr("Wrote %1").arg(path), 6000);
    } catch (const std::exception& e) {
        showError(tr("Export model"), QString::fromStdString(e.what()));
    }
}

void MainWindow::saveSessionTo(const std::string& path) { session::saveSession(path, captureSession(store_, module_)); }

void MainWindow::loadSessionFrom(const std::string& path) {
    const session::Session s = session::loadSession(path);  // throws before anything changes
    view_->resetViewState();
    restoreSession(s, store_, module_, [this](const std::string& id) { activateModule(id); });
    view_->resetCamera();
    view_->render();
}

void MainWindow::saveSessionDialog() {
    QString path = QFileDialog::getSaveFileName(this, tr("Save session"), QString(), tr("Planner sessions (*.planner)"));
    if (path.isEmpty()) return;
    if (!path.endsWith(".planner")) path += ".planner";
    try {
        saveSessionTo(path.toStdString());
        statusBar()->showMessage(tr("Saved %1").arg(path), 6000);
    } catch (const std::exception& e) {
        showError(tr("Save session"), QString::fromStdString(e.what()));
    }
}

void MainWindow::openSessionDialog() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open session"), QString(), tr("Planner sessions (*.planner)"));
    if (path.isEmpty()) return;
    try {
        loadSessionFrom(path.toStdString());
    } catch (const std::exception& e) {
        showError(tr("Open session"), QString::fromStdString(e.what()));
    }
}

void MainWindow::showError(const QString& title, const QString& message) { QMessageBox::warning(this, title, message); }

}  // namespace planner::app

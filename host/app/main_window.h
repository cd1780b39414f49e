#pragma once
// The desktop window: model list (left), 3D view (centre), the active module's panel (right
// dock), File / Modules / View menus. Knows no module: everything goes through the bridge.
#include <optional>
#include <string>
#include <vector>

#include <QMainWindow>

#include "active_module.h"
#include "panel_bridge.h"
#include "panel_files.h"
#include "planner/host/model_store.h"
#include "planner/units.h"

class QDockWidget;
class QLabel;
class QMenu;
class QWebChannel;
class QWebEngineView;

namespace planner::app {

class ModelListWidget;
class ModelView;
class PanelSchemeHandler;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    MainWindow(host::ModelStore& store, ActiveModule& module, PanelBridge& bridge, std::vector<ModuleChoice> modules,
               QWidget* parent = nullptr);
    ~MainWindow() override;

    // Throws with a readable message. `unit` empty: the file's, else asked (when `mayAsk`) or dm.
    std::optional<std::string> importFile(const std::string& path, std::optional<LengthUnit> unit, double scale, bool mayAsk);
    // By module id; throws std::runtime_error (unknown, refused, failed to create).
    void activateModule(const std::string& moduleId);
    void saveSessionTo(const std::string& path);    // throws session::SessionError
    void loadSessionFrom(const std::string& path);  // throws session::SessionError
    // Pumps events until the panel page finished loading (true) or `timeoutMs` passed.
    bool waitForPanel(int timeoutMs);
    ModelView* view() { return view_; }

private:
    void buildMenus();
    void rebuildModulesMenu();
    void onStoreChange(const std::string& id);
    void onModuleEvent(const Json& event);
    void runViewCommand(const QString& command, const QString& argsJson);
    void showPanel();
    void openModelDialog();
    void exportModelDialog(const QString& modelId);
    void saveSessionDialog();
    void openSessionDialog();
    void showError(const QString& title, const QString& message);

    host::ModelStore& store_;
    ActiveModule& module_;
    PanelBridge& bridge_;
    std::vector<ModuleChoice> modules_;
    PanelFiles files_;
    ModelListWidget* list_;
    ModelView* view_;
    QDockWidget* panelDock_;
    QWebEngineView* panel_;
    QWebChannel* channel_;
    PanelSchemeHandler* scheme_;
    QMenu* modulesMenu_ = nullptr;
    int storeToken_ = 0;
    int moduleToken_ = 0;
    bool panelLoaded_ = false;
};

}  // namespace planner::app

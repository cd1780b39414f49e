#include "panel_server_mode.h"

#include <iostream>

#include <QCoreApplication>

#include "active_module.h"
#include "panel_bridge.h"
#include "panel_files.h"
#include "panel_http_server.h"
#include "panel_socket_server.h"
#include "planner/host/script_runner.h"
#include "qt_main_thread_queue.h"

namespace planner::app {

int runPanelServer(const AppOptions& options) {
    QtMainThreadQueue mainThread;
    host::ModelStore store;
    ActiveModule module(store, mainThread);

    const std::vector<ModuleChoice> choices = discoverModules(executableDir());
    const ModuleChoice* chosen = nullptr;
    for (const ModuleChoice& c : choices) {
        if (!c.ok) {
            std::cerr << "planner: refused " << c.path << ": " << c.message << "\n";
            continue;
        }
        if (options.module.empty() ? !c.descriptor.panelDir.empty() : c.descriptor.id == options.module) {
            chosen = &c;
            break;
        }
    }
    if (!chosen) {
        std::cerr << "planner: no usable module" << (options.module.empty() ? std::string(" with a panel")
                                                                            : " '" + options.module + "'")
                  << " in the module search path\n";
        return 1;
    }
    try {
        module.activate(chosen->path);
        if (!options.model.empty()) {
            const std::string id = host::loadModelFile(store, options.model, options.units, options.scale);
            std::cout << "MODEL_ID " << id << std::endl;
        }
    } catch (const std::exception& e) {
        std::cerr << "planner: " << e.what() << "\n";
        return 1;
    }

    PanelBridge bridge(module, store);
    PanelFiles files;
    files.setModulePanel(QString::fromStdString(module.id()), QString::fromStdString(module.panelDir()));
    PanelHttpServer http(files);
    if (!http.listen(0)) {
        std::cerr << "planner: cannot open an HTTP port on 127.0.0.1\n";
        return 1;
    }
    const QString httpOrigin = QStringLiteral("http://127.0.0.1:%1").arg(http.port());
    PanelSocketServer sockets(&bridge);
    if (!sockets.listen(static_cast<quint16>(options.port), httpOrigin)) {
        std::cerr << "planner: cannot listen on ws://127.0.0.1:" << options.port << "\n";
        return 1;
    }
    std::cout << "WS_URL ws://127.0.0.1:" << sockets.port() << "\n"
              << "PANEL_URL " << httpOrigin.toStdString() << "/modules/" << module.id()
              << "/index.html?ws=ws://127.0.0.1:" << sockets.port() << std::endl;
    return QCoreApplication::exec();
}

}  // namespace planner::app

#pragma once
// The one generic QObject a panel talks to (published as "bridge" on a QWebChannel, over
// qt.webChannelTransport in the window and over a WebSocket in --panel-server mode).
// It knows no module: "host.*" methods are the host's own, every other method is forwarded
// to the active module's JSON command of that name, and every module event is re-emitted.
// The host's own event: {"type": "host.models_changed", "change": "added"|"removed"|"changed",
// "model_id"} whenever the model store changes (a panel's model list stays current).
#include <functional>
#include <map>
#include <string>

#include <QObject>
#include <QString>

#include "active_module.h"
#include "planner/host/model_store.h"
#include "planner/json.h"

namespace planner::app {

class PanelBridge : public QObject {
    Q_OBJECT
public:
    PanelBridge(ActiveModule& module, host::ModelStore& store, QObject* parent = nullptr);
    ~PanelBridge() override;

    // From JS: returns '{"ok":true,"result":...}' or '{"ok":false,"error":"..."}'.
    //   host.models               → [{id, name, vertex_count, triangle_count, visible, metadata}]
    //   host.module               → {id, name, version} of the active module, or null
    //   host.load_model {path, units?, scale?} → {id}
    //   and what the window adds with setHostMethod (host.report: File > Export report…)
    Q_INVOKABLE QString call(const QString& method, const QString& argsJson);

    // The same from C++ (script runner, view picks).
    Json callJson(const std::string& method, const Json& args);

    // A "host.*" method the window offers (the bridge has no widgets); an empty handler removes it.
    // The handler's result is the reply's "result"; an exception its "error".
    void setHostMethod(const std::string& method, std::function<Json(const Json& args)> handler);

signals:
    void event(const QString& json);

private:
    Json hostCall(const std::string& method, const Json& args);

    ActiveModule& module_;
    host::ModelStore& store_;
    int token_ = 0;
    int storeToken_ = 0;
    std::map<std::string, std::function<Json(const Json&)>> hostMethods_;
};

// nlohmann's dump, but never throwing on invalid UTF-8 from a module.
QString toQString(const Json& value);

}  // namespace planner::app

#include "panel_bridge.h"

#include "planner/host/script_runner.h"

namespace planner::app {

QString toQString(const Json& value) {
    return QString::fromStdString(value.dump(-1, ' ', false, Json::error_handler_t::replace));
}

PanelBridge::PanelBridge(ActiveModule& module, host::ModelStore& store, QObject* parent)
    : QObject(parent), module_(module), store_(store) {
    // An animated scene's frames (view.scene, tens a second, thousands of positions) are for the
    // view alone: written out for the panel they would cost the UI thread more than drawing them.
    token_ = module_.subscribe([this](const Json& e) {
        if (e.value("type", "") != "view.scene") emit event(toQString(e));
    });
    storeToken_ = store_.subscribe([this](host::ModelChange change, const std::string& id) {
        const char* name = change == host::ModelChange::Added ? "added" : change == host::ModelChange::Removed ? "removed" : "changed";
        emit event(toQString(Json{{"type", "host.models_changed"}, {"change", name}, {"model_id", id}}));
    });
}

PanelBridge::~PanelBridge() {
    module_.unsubscribe(token_);
    store_.unsubscribe(storeToken_);
}

QString PanelBridge::call(const QString& method, const QString& argsJson) {
    Json args = Json::object();
    if (!argsJson.trimmed().isEmpty()) {
        try {
            args = Json::parse(argsJson.toStdString());
        } catch (const std::exception& e) {
            return toQString(Json{{"ok", false}, {"error", std::string("the arguments are not JSON: ") + e.what()}});
        }
    }
    return toQString(callJson(method.toStdString(), args));
}

Json PanelBridge::callJson(const std::string& method, const Json& args) {
    if (!args.is_object()) return Json{{"ok", false}, {"error", method + ": the arguments must be a JSON object"}};
    if (method.rfind("host.", 0) == 0) {
        try {
            return Json{{"ok", true}, {"result", hostCall(method, args)}};
        } catch (const std::exception& e) {
            return Json{{"ok", false}, {"error", e.what()}};
        }
    }
    return module_.call(method, args);
}

void PanelBridge::setHostMethod(const std::string& method, std::function<Json(const Json& args)> handler) {
    if (handler) hostMethods_[method] = std::move(handler);
    else hostMethods_.erase(method);
}

Json PanelBridge::hostCall(const std::string& method, const Json& args) {
    if (const auto it = hostMethods_.find(method); it != hostMethods_.end()) return it->second(args);
    if (method == "host.models") {
        Json out = Json::array();
        for (const std::string& id : store_.ids()) {
            const host::StoredModel* m = store_.find(id);
            out.push_back(Json{{"id", m->id},
                               {"name", m->name},
                               {"vertex_count", m->mesh.V.rows()},
                               {"triangle_count", m->mesh.F.rows()},
                               {"visible", m->visible},
                               {"metadata", m->metadata}});
        }
        return out;
    }
    if (method == "host.module") {
        if (!module_.instance()) return nullptr;
        const auto& d = module_.instance()->descriptor();
        return Json{{"id", d.id}, {"name", d.name}, {"version", d.version}};
    }
    if (method == "host.load_model") {
        const std::string path = args.value("path", "");
        if (path.empty()) throw std::invalid_argument("host.load_model needs {\"path\": ...}");
        return Json{{"id", host::loadModelFile(store_, path, args.value("units", "dm"), args.value("scale", 1.0))}};
    }
    throw std::invalid_argument("unknown host method '" + method + "' (host.models, host.module, host.load_model)");
}

}  // namespace planner::app

#pragma once
// What the host serves to panels, by URL path, the same in the window (planner: scheme) and
// in --panel-server mode (HTTP):
//   /modules/<id>/<file>   the module's panel folder
//   /host/qwebchannel.js   Qt's own, out of its resource
//   /host/planner-bridge.js and other host scripts (host/app/web, compiled in)
#include <map>
#include <optional>

#include <QByteArray>
#include <QString>

namespace planner::app {

struct ServedFile {
    QByteArray body;
    QByteArray mimeType;
};

class PanelFiles {
public:
    PanelFiles();
    void setModulePanel(const QString& moduleId, const QString& panelDir);
    // nullopt for anything outside those folders (no "..", no symlink escapes).
    std::optional<ServedFile> get(const QString& urlPath) const;
    static QByteArray mimeTypeFor(const QString& fileName);

private:
    std::map<QString, QString> panels_;  // id → canonical folder
};

}  // namespace planner::app

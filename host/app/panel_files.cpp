#include "panel_files.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QUrl>

// The host scripts are compiled into a static library: its resources need an explicit init.
static void initHostWebResources() { Q_INIT_RESOURCE(host_web); }

namespace planner::app {

namespace {

std::optional<QByteArray> readFile(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return std::nullopt;
    return file.readAll();
}

}  // namespace

PanelFiles::PanelFiles() { initHostWebResources(); }

void PanelFiles::setModulePanel(const QString& moduleId, const QString& panelDir) {
    const QString canonical = QFileInfo(panelDir).canonicalFilePath();
    if (!canonical.isEmpty()) panels_[moduleId] = canonical;
}

QByteArray PanelFiles::mimeTypeFor(const QString& fileName) {
    const QString ext = QFileInfo(fileName).suffix().toLower();
    if (ext == "html" || ext == "htm") return "text/html; charset=utf-8";
    if (ext == "js" || ext == "mjs") return "text/javascript; charset=utf-8";
    if (ext == "css") return "text/css; charset=utf-8";
    if (ext == "json") return "application/json";
    if (ext == "svg") return "image/svg+xml";
    if (ext == "png") return "image/png";
    if (ext == "jpg" || ext == "jpeg") return "image/jpeg";
    if (ext == "woff2") return "font/woff2";
    return "application/octet-stream";
}

std::optional<ServedFile> PanelFiles::get(const QString& urlPath) const {
    const QString path = QUrl::fromPercentEncoding(urlPath.toUtf8());
    const QStringList parts = path.split('/', Qt::SkipEmptyParts);
    if (parts.contains("..")) return std::nullopt;
    if (parts.size() == 2 && parts[0] == "host") {
        const QString resource = parts[1] == "qwebchannel.js" ? QStringLiteral(":/qtwebchannel/qwebchannel.js")
                                                              : QStringLiteral(":/planner/host/") + parts[1];
        if (auto body = readFile(resource)) return ServedFile{*body, mimeTypeFor(parts[1])};
        return std::nullopt;
    }
    if (parts.size() >= 3 && parts[0] == "modules") {
        const auto it = panels_.find(parts[1]);
        if (it == panels_.end()) return std::nullopt;
        const QString root = it->second;
        const QString file = QFileInfo(root + "/" + parts.mid(2).join('/')).canonicalFilePath();
        if (file.isEmpty() || !file.startsWith(root + "/") || !QFileInfo(file).isFile()) return std::nullopt;
        if (auto body = readFile(file)) return ServedFile{*body, mimeTypeFor(file)};
    }
    return std::nullopt;
}

}  // namespace planner::app

#include "panel_scheme_handler.h"

#include <QBuffer>
#include <QWebEngineUrlRequestJob>
#include <QWebEngineUrlScheme>

namespace planner::app {

void registerPlannerScheme() {
    QWebEngineUrlScheme scheme("planner");
    scheme.setSyntax(QWebEngineUrlScheme::Syntax::Host);
    scheme.setFlags(QWebEngineUrlScheme::SecureScheme | QWebEngineUrlScheme::LocalScheme |
                    QWebEngineUrlScheme::LocalAccessAllowed | QWebEngineUrlScheme::CorsEnabled);
    QWebEngineUrlScheme::registerScheme(scheme);
}

QUrl panelUrl(const QString& moduleId) { return QUrl(QStringLiteral("planner://app/modules/") + moduleId + "/index.html"); }

PanelSchemeHandler::PanelSchemeHandler(const PanelFiles& files, QObject* parent)
    : QWebEngineUrlSchemeHandler(parent), files_(files) {}

void PanelSchemeHandler::requestStarted(QWebEngineUrlRequestJob* job) {
    const auto file = files_.get(job->requestUrl().path());
    if (!file) {
        job->fail(QWebEngineUrlRequestJob::UrlNotFound);
        return;
    }
    auto* buffer = new QBuffer(job);
    buffer->setData(file->body);
    buffer->open(QIODevice::ReadOnly);
    const QByteArray mime = file->mimeType.split(';').first().trimmed();
    job->reply(mime, buffer);
}

}  // namespace planner::app

#pragma once
// planner://app/<path> inside QtWebEngine: the same files as the panel server's HTTP.
#include <QWebEngineUrlSchemeHandler>

#include "panel_files.h"

namespace planner::app {

// Before the QApplication exists.
void registerPlannerScheme();
QUrl panelUrl(const QString& moduleId);  // planner://app/modules/<id>/index.html

class PanelSchemeHandler : public QWebEngineUrlSchemeHandler {
    Q_OBJECT
public:
    PanelSchemeHandler(const PanelFiles& files, QObject* parent = nullptr);
    void requestStarted(QWebEngineUrlRequestJob* job) override;

private:
    const PanelFiles& files_;
};

}  // namespace planner::app

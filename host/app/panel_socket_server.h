#pragma once
// The bridge over a QWebSocketServer on 127.0.0.1 (--panel-server): every client gets the
// same published "bridge" object through one QWebChannel.
#include <QObject>
#include <QWebChannel>
#include <QWebSocketServer>

namespace planner::app {

class PanelSocketServer : public QObject {
    Q_OBJECT
public:
    explicit PanelSocketServer(QObject* bridge, QObject* parent = nullptr);
    // 0 = any free port. Browsers send an Origin; only `allowedOrigin` (the panel's own
    // HTTP server) is accepted then, so another web page cannot drive the module.
    bool listen(quint16 port, const QString& allowedOrigin);
    quint16 port() const { return server_.serverPort(); }

private:
    void onConnection();

    QWebSocketServer server_;
    QWebChannel channel_;
    QString allowedOrigin_;
};

}  // namespace planner::app

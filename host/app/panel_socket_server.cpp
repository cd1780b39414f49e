#include "panel_socket_server.h"

#include <QWebSocket>

#include "websocket_transport.h"

namespace planner::app {

PanelSocketServer::PanelSocketServer(QObject* bridge, QObject* parent)
    : QObject(parent), server_(QStringLiteral("planner"), QWebSocketServer::NonSecureMode) {
    channel_.registerObject(QStringLiteral("bridge"), bridge);
    connect(&server_, &QWebSocketServer::newConnection, this, &PanelSocketServer::onConnection);
}

bool PanelSocketServer::listen(quint16 port, const QString& allowedOrigin) {
    allowedOrigin_ = allowedOrigin;
    return server_.listen(QHostAddress::LocalHost, port);
}

void PanelSocketServer::onConnection() {
    while (QWebSocket* socket = server_.nextPendingConnection()) {
        const QString origin = socket->origin();
        if (!origin.isEmpty() && origin != allowedOrigin_ && origin != QLatin1String("null") &&
            !origin.startsWith(QLatin1String("file://"))) {
            socket->close(QWebSocketProtocol::CloseCodePolicyViolated, QStringLiteral("origin not allowed"));
            socket->deleteLater();
            continue;
        }
        channel_.connectTo(new WebSocketTransport(socket));
    }
}

}  // namespace planner::app

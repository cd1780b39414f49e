#include "websocket_transport.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QWebSocket>

namespace planner::app {

WebSocketTransport::WebSocketTransport(QWebSocket* socket) : QWebChannelAbstractTransport(socket), socket_(socket) {
    connect(socket_, &QWebSocket::textMessageReceived, this, &WebSocketTransport::onText);
    connect(socket_, &QWebSocket::disconnected, socket_, &QObject::deleteLater);  // deletes us too
}

WebSocketTransport::~WebSocketTransport() = default;

void WebSocketTransport::sendMessage(const QJsonObject& message) {
    socket_->sendTextMessage(QString::fromUtf8(QJsonDocument(message).toJson(QJsonDocument::Compact)));
}

void WebSocketTransport::onText(const QString& text) {
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(text.toUtf8(), &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject()) return;  // not a channel message
    emit messageReceived(doc.object(), this);
}

}  // namespace planner::app

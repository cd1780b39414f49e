#pragma once
// QWebChannel's transport over one QWebSocket (as in Qt's standalone example).
#include <QWebChannelAbstractTransport>

class QWebSocket;

namespace planner::app {

class WebSocketTransport : public QWebChannelAbstractTransport {
    Q_OBJECT
public:
    explicit WebSocketTransport(QWebSocket* socket);  // takes ownership of the socket
    ~WebSocketTransport() override;
    void sendMessage(const QJsonObject& message) override;

private:
    void onText(const QString& text);
    QWebSocket* socket_;
};

}  // namespace planner::app

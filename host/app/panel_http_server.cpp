#include "panel_http_server.h"

#include <QTcpSocket>
#include <QUrl>

namespace planner::app {

PanelHttpServer::PanelHttpServer(const PanelFiles& files, QObject* parent) : QObject(parent), files_(files) {
    connect(&server_, &QTcpServer::newConnection, this, &PanelHttpServer::onConnection);
}

bool PanelHttpServer::listen(quint16 port) { return server_.listen(QHostAddress::LocalHost, port); }

void PanelHttpServer::onConnection() {
    while (QTcpSocket* socket = server_.nextPendingConnection()) {
        auto* buffer = new QByteArray;
        connect(socket, &QTcpSocket::disconnected, socket, &QObject::deleteLater);
        connect(socket, &QObject::destroyed, [buffer] { delete buffer; });
        connect(socket, &QTcpSocket::readyRead, this, [this, socket, buffer] {
            buffer->append(socket->readAll());
            if (buffer->size() > 64 * 1024) {
                socket->abort();
                return;
            }
            if (buffer->contains("\r\n\r\n")) {
                answer(socket, *buffer);
                buffer->clear();
            }
        });
    }
}

void PanelHttpServer::answer(QTcpSocket* socket, const QByteArray& request) {
    const QList<QByteArray> line = request.left(request.indexOf("\r\n")).split(' ');
    QByteArray status = "200 OK", type = "text/plain; charset=utf-8", body;
    if (line.size() < 2 || (line[0] != "GET" && line[0] != "HEAD")) {
        status = "405 Method Not Allowed";
        body = "GET only\n";
    } else {
        const QString path = QUrl(QString::fromUtf8(line[1])).path();
        if (path == QLatin1String("/favicon.ico")) {
            status = "204 No Content";  // panels have none; spare the browser console a 404
        } else if (auto file = files_.get(path)) {
            body = file->body;
            type = file->mimeType;
        } else {
            status = "404 Not Found";
            body = "not found: " + path.toUtf8() + "\n";
        }
    }
    QByteArray reply = "HTTP/1.0 " + status + "\r\nContent-Type: " + type +
                       "\r\nContent-Length: " + QByteArray::number(body.size()) +
                       "\r\nCache-Control: no-store\r\nConnection: close\r\n\r\n";
    if (line.value(0) != "HEAD") reply += body;
    socket->write(reply);
    socket->disconnectFromHost();
}

}  // namespace planner::app

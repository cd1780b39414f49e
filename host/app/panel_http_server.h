#pragma once
// A tiny HTTP/1.0 file server on 127.0.0.1 for --panel-server mode: GET only, PanelFiles only.
#include <QObject>
#include <QTcpServer>

#include "panel_files.h"

namespace planner::app {

class PanelHttpServer : public QObject {
    Q_OBJECT
public:
    PanelHttpServer(const PanelFiles& files, QObject* parent = nullptr);
    bool listen(quint16 port = 0);  // 127.0.0.1 only; 0 = any free port
    quint16 port() const { return server_.serverPort(); }

private:
    void onConnection();
    void answer(QTcpSocket* socket, const QByteArray& request);

    const PanelFiles& files_;
    QTcpServer server_;
};

}  // namespace planner::app

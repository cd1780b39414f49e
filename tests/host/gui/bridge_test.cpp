// The panel bridge over a WebSocket, end to end: `planner --panel-server` with a real module,
// spoken to by Qt's own WebSocket client in the QWebChannel protocol (what qwebchannel.js
// does in a browser), plus the tiny HTTP server that serves the panel and host scripts.
#include <functional>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QNetworkAccessManager>
#include <QNetworkReply>
#include <QProcess>
#include <QWebSocket>
#include <gtest/gtest.h>

#include "test_paths.h"

namespace {

// QWebChannel's message types (qwebchannel.js).
enum { kSignal = 1, kInit = 3, kInvoke = 6, kConnectToSignal = 7, kResponse = 10 };

bool waitUntil(const std::function<bool()>& done, int timeoutMs) {
    QElapsedTimer timer;
    timer.start();
    while (!done() && timer.elapsed() < timeoutMs) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
    return done();
}

class PanelServer : public ::testing::Test {
protected:
    void SetUp() override {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("PLANNER_MODULE_PATH", PLANNER_GUI_FIXTURE_MODULE_DIR);
        server_.setProcessEnvironment(env);
        server_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        server_.start(PLANNER_BIN_DIR "/planner",
                      {"--panel-server", "--module", "view-demo", "--model",
                       QString::fromStdString(planner::test::phantomHead()), "--units", "dm"});
        ASSERT_TRUE(waitUntil(
            [this] {
                while (server_.canReadLine()) {
                    const QString line = QString::fromUtf8(server_.readLine()).trimmed();
                    if (line.startsWith("WS_URL ")) wsUrl_ = line.mid(7);
                    if (line.startsWith("PANEL_URL ")) panelUrl_ = line.mid(10);
                }
                return !panelUrl_.isEmpty() || server_.state() == QProcess::NotRunning;
            },
            60000));
        ASSERT_FALSE(panelUrl_.isEmpty()) << "planner --panel-server did not print PANEL_URL";
        ASSERT_FALSE(wsUrl_.isEmpty());
    }
    void TearDown() override {
        socket_.close();
        server_.terminate();
        if (!server_.waitForFinished(10000)) server_.kill();
        server_.waitForFinished(5000);
    }

    QByteArray httpGet(const QString& url, int* status) {
        QNetworkAccessManager manager;
        QNetworkReply* reply = manager.get(QNetworkRequest(QUrl(url)));
        waitUntil([reply] { return reply->isFinished(); }, 20000);
        *status = reply->attribute(QNetworkRequest::HttpStatusCodeAttribute).toInt();
        const QByteArray body = reply->readAll();
        reply->deleteLater();
        return body;
    }

    void connectChannel() {
        QObject::connect(&socket_, &QWebSocket::textMessageReceived, [this](const QString& text) {
            messages_.push_back(QJsonDocument::fromJson(text.toUtf8()).object());
        });
        socket_.open(QUrl(wsUrl_));
        ASSERT_TRUE(waitUntil([this] { return socket_.state() == QAbstractSocket::ConnectedState; }, 20000));
        const QJsonObject init = request({{"type", kInit}});
        const QJsonObject bridge = init["data"].toObject()["bridge"].toObject();
        ASSERT_FALSE(bridge.isEmpty()) << "no 'bridge' object published";
        for (const auto m : bridge["methods"].toArray())
            if (m.toArray()[0].toString() == "call" && callIndex_ < 0) callIndex_ = m.toArray()[1].toInt();
        for (const auto s : bridge["signals"].toArray())
            if (s.toArray()[0].toString() == "event") eventIndex_ = s.toArray()[1].toInt();
        ASSERT_GE(callIndex_, 0);
        ASSERT_GE(eventIndex_, 0);
        send({{"type", kConnectToSignal}, {"object", "bridge"}, {"signal", eventIndex_}});
    }

    void send(QJsonObject message) { socket_.sendTextMessage(QJsonDocument(message).toJson(QJsonDocument::Compact)); }

    QJsonObject request(QJsonObject message) {
        const int id = nextId_++;
        message["id"] = id;
        send(message);
        QJsonObject reply;
        waitUntil(
            [&] {
                for (const auto& m : messages_)
                    if (m["type"].toInt() == kResponse && m["id"].toInt() == id) reply = m;
                return !reply.isEmpty();
            },
            20000);
        return reply;
    }

    // bridge.call(method, argsJson) → the parsed '{"ok":...}' reply.
    QJsonObject call(const QString& method, const QJsonObject& args) {
        const QJsonObject reply = request({{"type", kInvoke}, {"object", "bridge"}, {"method", callIndex_},
                                           {"args", QJsonArray{method, QString::fromUtf8(QJsonDocument(args).toJson())}}});
        return QJsonDocument::fromJson(reply["data"].toString().toUtf8()).object();
    }

    // The next module event of `type` through the bridge's event signal.
    QJsonObject waitForEvent(const QString& type) {
        QJsonObject found;
        waitUntil(
            [&] {
                for (const auto& m : messages_) {
                    if (m["type"].toInt() != kSignal || m["signal"].toInt() != eventIndex_) continue;
                    const QJsonObject e = QJsonDocument::fromJson(m["args"].toArray()[0].toString().toUtf8()).object();
                    if (e["type"].toString() == type) found = e;
                }
                return !found.isEmpty();
            },
            20000);
        return found;
    }

    QProcess server_;
    QString wsUrl_, panelUrl_;
    QWebSocket socket_;
    std::vector<QJsonObject> messages_;
    int callIndex_ = -1, eventIndex_ = -1, nextId_ = 1;
};

}  // namespace

TEST_F(PanelServer, ServesThePanelAndTheHostScriptsOverHttp) {
    const QUrl url(panelUrl_);
    EXPECT_EQ("127.0.0.1", url.host());
    EXPECT_EQ("/modules/view-demo/index.html", url.path());
    const QString base = url.scheme() + "://" + url.host() + ":" + QString::number(url.port());
    int status = 0;
    EXPECT_TRUE(httpGet(panelUrl_, &status).contains("../../host/planner-bridge.js"));
    EXPECT_EQ(200, status);
    EXPECT_TRUE(httpGet(base + "/host/qwebchannel.js", &status).contains("QWebChannel"));
    EXPECT_EQ(200, status);
    EXPECT_TRUE(httpGet(base + "/host/planner-bridge.js", &status).contains("window.planner"));
    EXPECT_EQ(200, status);
    httpGet(base + "/modules/view-demo/../../../../etc/passwd", &status);
    EXPECT_EQ(404, status);
    httpGet(base + "/modules/view-demo/%2e%2e/%2e%2e/libview-demo.so", &status);
    EXPECT_EQ(404, status);
}

TEST_F(PanelServer, CallsAndEventsRoundTripOverTheWebSocket) {
    connectChannel();
    const QJsonObject state = call("state", {});
    ASSERT_TRUE(state["ok"].toBool()) << QJsonDocument(state).toJson().toStdString();
    EXPECT_EQ("READY", state["result"].toObject()["state"].toString());

    const QJsonObject models = call("host.models", {});
    ASSERT_TRUE(models["ok"].toBool());
    ASSERT_EQ(1, models["result"].toArray().size());
    const QString modelId = models["result"].toArray()[0].toObject()["id"].toString();

    ASSERT_TRUE(call("pick.start", {{"model_id", modelId}})["ok"].toBool());
    const QJsonObject pick = waitForEvent("view.pick");
    EXPECT_EQ("markers.add", pick["command"].toString());
    EXPECT_EQ(modelId, pick["model_id"].toString());

    const QJsonObject added = call("markers.add", {{"model_id", modelId}, {"position", QJsonArray{0.1, 0.2, 0.3}}, {"triangle", 5}});
    ASSERT_TRUE(added["ok"].toBool());
    EXPECT_EQ(1, waitForEvent("markers")["count"].toInt());
    const QJsonObject overlay = waitForEvent("view.overlay");
    EXPECT_DOUBLE_EQ(0.2, overlay["points"].toArray()[0].toArray()[1].toDouble());

    const QJsonObject unknown = call("no.such.command", {});
    EXPECT_FALSE(unknown["ok"].toBool());
    EXPECT_TRUE(unknown["error"].toString().contains("no.such.command")) << unknown["error"].toString().toStdString();
    const QJsonObject badHost = call("host.nothing", {});
    EXPECT_FALSE(badHost["ok"].toBool());
}

TEST_F(PanelServer, RefusesWebSocketsFromOtherOrigins) {
    QWebSocket intruder(QStringLiteral("http://evil.example"));
    bool closed = false;
    QObject::connect(&intruder, &QWebSocket::disconnected, [&] { closed = true; });
    intruder.open(QUrl(wsUrl_));
    EXPECT_TRUE(waitUntil([&] { return closed; }, 20000)) << "a foreign origin stayed connected";
}

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}

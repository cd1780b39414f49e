#pragma once
// Reading the real window's module panel (a QWebEngineView) from a test: the planner is started
// with QTWEBENGINE_REMOTE_DEBUGGING, and this client speaks the Chrome DevTools protocol to the
// panel's page. Tests use it to READ (where an element is, what the module's state is), never to
// act: clicks and keys go through xdotool onto the screen, as a surgeon's would.
// Needs a QCoreApplication (QWebSocket runs on its event loop).
#include <chrono>
#include <string>
#include <thread>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QNetworkAccessManager>
#include <QNetworkReply>
#include <QNetworkRequest>
#include <QTcpServer>
#include <QTimer>
#include <QWebSocket>

#include "planner/json.h"
#include "xdo_window.h"

namespace planner::test {

// A TCP port free now on 127.0.0.1 (for the planner's DevTools server).
inline int freeLocalPort() {
    QTcpServer probe;
    if (!probe.listen(QHostAddress::LocalHost, 0)) return 0;
    return probe.serverPort();
}

// An element's box on the screen (the panel's CSS pixels are screen pixels under Xvfb).
struct ScreenBox {
    int left = 0, top = 0, width = 0, height = 0;
    bool valid() const { return width > 0 && height > 0; }
    int centreX() const { return left + width / 2; }
    int centreY() const { return top + height / 2; }
};

class PanelDevTools {
public:
    explicit PanelDevTools(int port) : port_(port) {}

    // Opens the page whose URL contains `urlPart` (waited for up to `seconds`).
    bool connect(const std::string& urlPart, int seconds = 60) {
        const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
        while (std::chrono::steady_clock::now() < end) {
            const Json pages = Json::parse(httpGet("/json/list"), nullptr, false);
            if (pages.is_array())
                for (const Json& page : pages)
                    if (page.value("url", "").find(urlPart) != std::string::npos && page.contains("webSocketDebuggerUrl")) {
                        if (open(page["webSocketDebuggerUrl"].get<std::string>())) return true;
                    }
            std::this_thread::sleep_for(std::chrono::milliseconds(250));
        }
        return false;
    }

    // The value of a JavaScript expression in the panel (a promise is awaited); null on failure,
    // with lastError() saying why.
    Json evaluate(const std::string& expression, int seconds = 30) {
        const int id = ++nextId_;
        const Json request{{"id", id},
                           {"method", "Runtime.evaluate"},
                           {"params", {{"expression", expression}, {"awaitPromise", true}, {"returnByValue", true}}}};
        Json reply;
        QEventLoop loop;
        auto c = QObject::connect(&socket_, &QWebSocket::textMessageReceived, &loop, [&](const QString& text) {
            const Json m = Json::parse(text.toStdString(), nullptr, false);
            if (m.is_object() && m.value("id", -1) == id) {
                reply = m;
                loop.quit();
            }
        });
        QTimer::singleShot(seconds * 1000, &loop, &QEventLoop::quit);
        socket_.sendTextMessage(QString::fromStdString(request.dump()));
        loop.exec();
        QObject::disconnect(c);
        lastError_.clear();
        if (reply.is_null()) return lastError_ = "no reply from the panel's DevTools", nullptr;
        const Json& result = reply.value("result", Json::object());
        if (result.contains("exceptionDetails")) return lastError_ = result["exceptionDetails"].dump(), nullptr;
        return result.value("result", Json::object()).value("value", Json());
    }
    const std::string& lastError() const { return lastError_; }

    // The module's state, as the panel's own bridge reads it (window.planner.call).
    Json moduleState() { return evaluate("window.planner.call('state', {})"); }

    // Where `selector`'s element is on the screen, given the page's offset (calibrate first).
    ScreenBox box(const std::string& selector) {
        const Json r = evaluate("(function(){var e=document.querySelector(" + Json(selector).dump() +
                                "); if(!e) return null; var b=e.getBoundingClientRect();"
                                " return [b.left,b.top,b.width,b.height,window.innerHeight];})()");
        if (!r.is_array()) return {};
        ScreenBox b{int(r[0].get<double>()) + originX_, int(r[1].get<double>()) + originY_, int(r[2].get<double>()),
                    int(r[3].get<double>())};
        viewportHeight_ = int(r[4].get<double>());
        return b;
    }
    bool inView(const ScreenBox& b) const { return b.valid() && b.top >= originY_ && b.top + b.height <= originY_ + viewportHeight_; }

    // The screen position of the page's (0, 0): the pointer is moved onto the panel at a known
    // screen point and the page is asked where it saw it.
    bool calibrate(int screenX, int screenY) {
        evaluate("window.__testPointer = null; document.addEventListener('mousemove', function (e) {"
                 " window.__testPointer = [e.clientX, e.clientY]; }); true");
        for (int attempt = 0; attempt < 50; ++attempt) {
            xdo("mousemove " + std::to_string(screenX + attempt % 2) + " " + std::to_string(screenY));
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            const Json p = evaluate("window.__testPointer");
            if (p.is_array()) {
                originX_ = screenX + attempt % 2 - int(p[0].get<double>());
                originY_ = screenY - int(p[1].get<double>());
                box("body");  // the viewport's height
                return true;
            }
        }
        return false;
    }

    // Waits until `predicate` (a JavaScript expression, promises awaited) is true.
    bool waitFor(const std::string& predicate, int seconds) {
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < seconds * 1000) {
            if (evaluate(predicate) == Json(true)) return true;
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        return false;
    }

private:
    // The body of GET http://127.0.0.1:port/path ("" on any failure).
    std::string httpGet(const std::string& path) {
        QNetworkAccessManager http;
        QNetworkReply* reply = http.get(QNetworkRequest(QUrl(QString("http://127.0.0.1:%1%2").arg(port_).arg(QString::fromStdString(path)))));
        QEventLoop loop;
        QObject::connect(reply, &QNetworkReply::finished, &loop, &QEventLoop::quit);
        QTimer::singleShot(3000, &loop, &QEventLoop::quit);
        loop.exec();
        const std::string body = reply->isFinished() && reply->error() == QNetworkReply::NoError ? reply->readAll().toStdString() : "";
        reply->abort();
        reply->deleteLater();
        return body;
    }

    bool open(const std::string& url) {
        QEventLoop loop;
        auto c1 = QObject::connect(&socket_, &QWebSocket::connected, &loop, &QEventLoop::quit);
        auto c2 = QObject::connect(&socket_, QOverload<QAbstractSocket::SocketError>::of(&QWebSocket::error), &loop,
                                   &QEventLoop::quit);
        QTimer::singleShot(10000, &loop, &QEventLoop::quit);
        socket_.open(QUrl(QString::fromStdString(url)));
        loop.exec();
        QObject::disconnect(c1);
        QObject::disconnect(c2);
        return socket_.state() == QAbstractSocket::ConnectedState;
    }

    int port_;
    int nextId_ = 0;
    int originX_ = 0, originY_ = 0, viewportHeight_ = 0;
    std::string lastError_;
    QWebSocket socket_;
};

}  // namespace planner::test

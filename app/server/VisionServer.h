#pragma once
// VisionServer: the TCP end of `visguide serve` (Qt Network; core/ knows nothing of it).
// Connections are served on the thread that runs the Qt event loop; the requests themselves
// go, in order of arrival, to the RequestHandler on one worker thread (the vision pipeline keeps
// buffers from image to image and is not shared between threads), so a locate in progress never
// holds up accepting, parsing, errors, a token check or shutdown.
//
// Each connection gets its replies in the order it asked; its next request is read only when
// its previous reply is out, and its reading pauses while more than 1 MiB of replies wait to be
// sent, so a client cannot make the server hold more than about a line, an image sent with it
// ("image_bytes", at most max_image_bytes) and a reply for it.
// A client that disconnects mid-line or mid-request is forgotten (a reply to it is dropped).
// A connection with no complete request for `idle_timeout_ms` is told so and closed.
#include <QHostAddress>
#include <QObject>
#include <QThread>
#include <QTimer>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "limits/InputLimits.h"
#include "server/RequestHandler.h"

class QTcpServer;
class QTcpSocket;

namespace visguide::server {

struct ServerSettings {
    QHostAddress bind = QHostAddress::LocalHost;
    quint16 port = 0;              // 0: a free port
    std::string token;             // empty: no token asked for
    int idle_timeout_ms = 600000;  // 0: never
    int max_clients = limits::kMaxServerClients;
    std::size_t max_line_bytes = limits::kMaxRequestLineBytes;
    std::size_t max_image_bytes = limits::kMaxRequestImageBytes;  // of "image_bytes"
    int max_bad_tokens = 3;  // wrong tokens a connection may send before it is closed
};

class VisionServer : public QObject {
    Q_OBJECT
  public:
    VisionServer(std::unique_ptr<RequestHandler> handler, ServerSettings settings,
                 QObject* parent = nullptr);
    ~VisionServer() override;

    // Starts accepting. False, with `error` set to one line, when the address cannot be had.
    bool listen(std::string* error);
    QHostAddress address() const;
    quint16 port() const;

    // Stops accepting; every request already handed to the worker is finished and its reply
    // sent, then every connection is closed and drained() is emitted (at once when idle).
    void drain();

    // Connections open now, and requests answered since the start (both for "status").
    int clients() const { return static_cast<int>(sessions_.size()); }
    long long requestsServed() const { return served_; }

  signals:
    void drained();

  private:
    struct Session;
    void accept();
    void readFrom(quint64 id);
    void serveLine(Session& s, const std::string& line);
    bool takeImageBytes(Session& s);
    void serveRequest(Session& s, nlohmann::json request);
    void reply(Session& s, nlohmann::json reply, bool text);
    void deliver(quint64 id, nlohmann::json reply, bool text);
    void forget(quint64 id);
    void checkDrained();
    bool tokenMatches(const std::string& token) const;

    std::unique_ptr<RequestHandler> handler_;
    ServerSettings settings_;
    QTcpServer* listener_ = nullptr;
    QThread worker_thread_;
    QObject* worker_ = nullptr;  // lives on worker_thread_: the handler's calls are queued to it
    std::map<quint64, std::unique_ptr<Session>> sessions_;
    quint64 next_id_ = 1;
    long long served_ = 0;
    bool draining_ = false;
    bool drained_emitted_ = false;
};

}  // namespace visguide::server

#include "server/VisionServer.h"

#include <QTcpServer>
#include <QTcpSocket>
#include <algorithm>
#include <cstdint>
#include <exception>
#include <limits>

#include "limits/TextInput.h"
#include "server/ServerProtocol.h"

namespace visguide::server {
namespace {

// Replies waiting to be sent beyond which a connection's requests are no longer read.
constexpr qint64 kMaxUnsentBytes = 1 << 20;
// Read from a socket at most this much at a time (a line may span several reads).
constexpr qint64 kReadChunk = 16 << 10;
constexpr qint64 kReadBufferBytes = 256 << 10;

nlohmann::json errorReply(const std::string& message) {
    return {{"ok", false}, {"error", oneLine(message)}};
}

// The same, carrying the request's "id" as every reply to it does.
nlohmann::json errorReplyTo(const nlohmann::json& request, const std::string& message) {
    nlohmann::json r = errorReply(message);
    if (request.contains("id")) r["id"] = request["id"];
    return r;
}

}  // namespace

struct VisionServer::Session {
    quint64 id = 0;
    QTcpSocket* socket = nullptr;  // null once the peer has gone
    QTimer idle;
    std::string line;       // the request read so far (no newline yet)
    bool skipping = false;  // inside a line over the limit: dropped up to its newline
    bool busy = false;      // a request is with the worker
    bool authorized = false;
    bool text_mode = false;
    int bad_tokens = 0;
    bool closing = false;  // told to go (drain, idle, tokens): no more requests read
    // A request with "image_bytes": its image's bytes, read after its line.
    nlohmann::json awaiting;     // the request, until its bytes are in
    std::size_t bytes_left = 0;  // of the image, still to come
    std::string image;           // the bytes so far
    std::string image_refused;   // why the bytes are skipped (too many), else empty
};

VisionServer::VisionServer(std::unique_ptr<RequestHandler> handler, ServerSettings settings,
                           QObject* parent)
    : QObject(parent), handler_(std::move(handler)), settings_(std::move(settings)) {
    listener_ = new QTcpServer(this);
    listener_->setMaxPendingConnections(settings_.max_clients);
    connect(listener_, &QTcpServer::newConnection, this, &VisionServer::accept);
    worker_ = new QObject;  // no parent: it moves to the worker thread
    worker_->moveToThread(&worker_thread_);
    connect(&worker_thread_, &QThread::finished, worker_, &QObject::deleteLater);
    worker_thread_.setObjectName("vision worker");
    worker_thread_.start();
}

VisionServer::~VisionServer() {
    worker_thread_.quit();
    worker_thread_.wait();  // a request in progress finishes; its reply is dropped with us
}

bool VisionServer::listen(std::string* error) {
    if (listener_->listen(settings_.bind, settings_.port)) return true;
    if (error)
        *error = "cannot listen on " + settings_.bind.toString().toStdString() + ":" +
                 std::to_string(settings_.port) + ": " + listener_->errorString().toStdString();
    return false;
}

QHostAddress VisionServer::address() const { return listener_->serverAddress(); }
quint16 VisionServer::port() const { return listener_->serverPort(); }

bool VisionServer::tokenMatches(const std::string& token) const {
    // Compared in time independent of where the first difference is.
    const std::string& want = settings_.token;
    unsigned char diff = token.size() == want.size() ? 0 : 1;
    for (size_t i = 0; i < token.size(); ++i)
        diff |= static_cast<unsigned char>(token[i] ^ want[i % (want.empty() ? 1 : want.size())]);
    return diff == 0 && !want.empty();
}

void VisionServer::accept() {
    while (QTcpSocket* socket = listener_->nextPendingConnection()) {
        if (draining_ || static_cast<int>(sessions_.size()) >= settings_.max_clients) {
            const std::string why = draining_ ? "the server is shutting down"
                                              : "too many clients (at most " +
                                                    std::to_string(settings_.max_clients) + ")";
            socket->write((errorReply(why).dump() + "\n").c_str());
            socket->disconnectFromHost();
            connect(socket, &QTcpSocket::disconnected, socket, &QObject::deleteLater);
            continue;
        }
        auto session = std::make_unique<Session>();
        Session& s = *session;
        s.id = next_id_++;
        s.socket = socket;
        s.authorized = settings_.token.empty();
        const quint64 id = s.id;
        sessions_[id] = std::move(session);
        connect(socket, &QTcpSocket::readyRead, this, [this, id] { readFrom(id); });
        connect(socket, &QTcpSocket::bytesWritten, this, [this, id] { readFrom(id); });
        // Queued: disconnectFromHost() may emit disconnected() at once, inside a method that
        // still holds the session.
        connect(
            socket, &QTcpSocket::disconnected, this, [this, id] { forget(id); },
            Qt::QueuedConnection);
        // Qt stops reading from the network when this much waits unread, so a client that
        // sends faster than it is served is held back by TCP, not buffered here.
        socket->setReadBufferSize(kReadBufferBytes);
        if (settings_.idle_timeout_ms > 0) {
            s.idle.setSingleShot(true);
            s.idle.setInterval(settings_.idle_timeout_ms);
            connect(&s.idle, &QTimer::timeout, this, [this, id] {
                auto it = sessions_.find(id);
                if (it == sessions_.end() || it->second->busy || !it->second->socket) return;
                Session& idle = *it->second;
                reply(idle,
                      errorReply("no request for " +
                                 std::to_string(settings_.idle_timeout_ms / 1000) +
                                 " s: closing the connection"),
                      idle.text_mode);
                idle.closing = true;
                idle.socket->disconnectFromHost();
            });
            s.idle.start();
        }
    }
}

void VisionServer::readFrom(quint64 id) {
    auto it = sessions_.find(id);
    if (it == sessions_.end()) return;
    Session& s = *it->second;
    while (s.socket && !s.busy && !s.closing && s.socket->bytesToWrite() <= kMaxUnsentBytes) {
        if (s.bytes_left > 0) {
            if (takeImageBytes(s)) continue;
            if (s.socket->bytesAvailable() <= 0) break;
            const QByteArray chunk =
                s.socket->read(static_cast<qint64>(std::min<std::size_t>(s.bytes_left, 1 << 20)));
            s.line.append(chunk.constData(), static_cast<size_t>(chunk.size()));
            continue;
        }
        // A whole line in hand is served before more is read.
        const size_t nl = s.line.find('\n');
        if (nl != std::string::npos) {
            std::string line = s.line.substr(0, nl);
            s.line.erase(0, nl + 1);
            if (s.skipping) {  // the end of a line already refused
                s.skipping = false;
                continue;
            }
            if (!line.empty() && line.back() == '\r') line.pop_back();
            if (line.size() > settings_.max_line_bytes) {
                reply(s,
                      errorReply("request line longer than " +
                                 std::to_string(settings_.max_line_bytes) + " bytes"),
                      s.text_mode);
                continue;
            }
            if (line.find_first_not_of(" \t") == std::string::npos) continue;  // blank
            if (s.idle.interval() > 0) s.idle.start();
            serveLine(s, line);
            continue;
        }
        if (!s.skipping && s.line.size() > settings_.max_line_bytes + 1) {
            // Answered now, not when its newline comes: the client learns at once, and the
            // server holds no more than the limit of it.
            reply(s,
                  errorReply("request line longer than " +
                             std::to_string(settings_.max_line_bytes) + " bytes"),
                  s.text_mode);
            s.skipping = true;
        }
        if (s.skipping) s.line.clear();
        if (s.socket->bytesAvailable() <= 0) break;
        const QByteArray chunk = s.socket->read(kReadChunk);
        s.line.append(chunk.constData(), static_cast<size_t>(chunk.size()));
    }
}

void VisionServer::serveLine(Session& s, const std::string& line) {
    nlohmann::json request;
    try {
        requireJsonNesting(line, "request");
        request = nlohmann::json::parse(line);
    } catch (const std::exception& e) {
        reply(s, errorReply(std::string("not a JSON request: ") + e.what()), s.text_mode);
        return;
    }
    if (!request.is_object() || !request.contains("cmd") || !request["cmd"].is_string()) {
        reply(s, errorReply("a request is a JSON object with a \"cmd\" string"), s.text_mode);
        return;
    }
    if (!request.contains("image_bytes")) {
        serveRequest(s, std::move(request));
        return;
    }
    // The image's bytes follow the line: they are read (or skipped) before anything is said,
    // so the next line is found where the client put it.
    const nlohmann::json& count = request["image_bytes"];
    if (!count.is_number_unsigned() || count.get<std::uint64_t>() == 0) {
        reply(s,
              errorReplyTo(request,
                           "\"image_bytes\" must be the byte count (1 or more) of the image file "
                           "that follows the line"),
              s.text_mode);
        return;
    }
    const std::uint64_t n = count.get<std::uint64_t>();
    s.awaiting = std::move(request);
    s.bytes_left = static_cast<std::size_t>(
        std::min<std::uint64_t>(n, std::numeric_limits<std::size_t>::max()));
    s.image.clear();
    s.image_refused.clear();
    // Held only as the bytes come (no reservation up front), and not at all for a connection
    // that has shown no token and sends none: those bytes are skipped.
    if (n > settings_.max_image_bytes)
        s.image_refused = "\"image_bytes\" " + std::to_string(n) + " is over the limit of " +
                          std::to_string(settings_.max_image_bytes) + " bytes";
    else if (!s.authorized && !s.awaiting.contains("token"))
        s.image_refused =
            "a token is required: send {\"cmd\":\"auth\",\"token\":...} first, or a \"token\" "
            "field with each request";
}

// Moves the image bytes in hand into the awaited request; true once they are all in and the
// request has been served (or refused).
bool VisionServer::takeImageBytes(Session& s) {
    const std::size_t take = std::min(s.bytes_left, s.line.size());
    if (s.image_refused.empty()) s.image.append(s.line, 0, take);
    s.line.erase(0, take);
    s.bytes_left -= take;
    if (s.bytes_left > 0) return false;
    nlohmann::json request = std::move(s.awaiting);
    s.awaiting = nullptr;
    if (s.idle.interval() > 0) s.idle.start();
    if (!s.image_refused.empty()) {
        reply(s, errorReplyTo(request, s.image_refused), s.text_mode);
        return true;
    }
    request["image_data"] =
        nlohmann::json::binary(std::vector<std::uint8_t>(s.image.begin(), s.image.end()));
    std::string().swap(s.image);
    serveRequest(s, std::move(request));
    return true;
}

void VisionServer::serveRequest(Session& s, nlohmann::json request) {
    bool text = s.text_mode;
    if (request.contains("reply")) {
        const nlohmann::json& r = request["reply"];
        if (r != "text" && r != "json") {
            reply(s, errorReply("\"reply\" must be \"text\" or \"json\""), text);
            return;
        }
        text = r == "text";
    }
    const std::string cmd = request["cmd"];
    nlohmann::json id = request.contains("id") ? request["id"] : nlohmann::json();
    auto withId = [&id](nlohmann::json r) {
        if (!id.is_null()) r["id"] = id;
        return r;
    };

    // The token first: nothing else is looked at for a connection that has not shown it.
    const bool has_token = request.contains("token");
    if (has_token || cmd == "auth") {
        const nlohmann::json& t = has_token ? request["token"] : nlohmann::json();
        const bool good =
            settings_.token.empty() || (t.is_string() && tokenMatches(t.get<std::string>()));
        if (!good) {
            ++s.bad_tokens;
            reply(s, withId(errorReply(t.is_string() ? "wrong token" : "no \"token\" string")),
                  text);
            if (s.bad_tokens >= settings_.max_bad_tokens) {
                s.closing = true;
                s.socket->disconnectFromHost();
            }
            return;
        }
        s.authorized = true;
    }
    if (!s.authorized) {
        reply(s,
              withId(errorReply(
                  "a token is required: send {\"cmd\":\"auth\",\"token\":...} first, or a "
                  "\"token\" field with each request")),
              text);
        return;
    }
    if (cmd == "auth") {
        reply(s, withId({{"ok", true}}), text);
        return;
    }
    if (cmd == "mode") {
        if (!request.contains("reply")) {
            reply(s, withId(errorReply("mode needs \"reply\": \"text\" or \"json\"")), text);
            return;
        }
        s.text_mode = text;
        reply(s, withId({{"ok", true}, {"reply", text ? "text" : "json"}}), text);
        return;
    }

    // The command itself, on the worker; this connection reads nothing more until it answers.
    s.busy = true;
    const quint64 sid = s.id;
    const bool status = cmd == "status";
    RequestHandler* handler = handler_.get();
    QMetaObject::invokeMethod(
        worker_,
        [this, handler, sid, request, id, text, status] {
            nlohmann::json r;
            try {
                r = handler->handle(request);
                if (!r.is_object()) r = nlohmann::json::object();
                r["ok"] = true;
            } catch (const std::exception& e) {
                r = errorReply(e.what());
            }
            if (!id.is_null()) r["id"] = id;
            QMetaObject::invokeMethod(
                this,
                [this, sid, r, text, status]() mutable {
                    if (status && r.value("ok", false)) {
                        r["clients"] = clients();
                        r["requests"] = served_;
                    }
                    deliver(sid, std::move(r), text);
                },
                Qt::QueuedConnection);
        },
        Qt::QueuedConnection);
}

void VisionServer::reply(Session& s, nlohmann::json r, bool text) {
    ++served_;
    if (!s.socket || s.socket->state() != QAbstractSocket::ConnectedState) return;
    // A message may quote the client's bytes (a path, the parser's "last read"): bytes that
    // are not UTF-8 are replaced, so a reply is always valid JSON.
    const std::string line =
        (text ? textReply(r) : r.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)) +
        "\n";
    s.socket->write(line.data(), static_cast<qint64>(line.size()));
}

void VisionServer::deliver(quint64 id, nlohmann::json r, bool text) {
    auto it = sessions_.find(id);
    if (it == sessions_.end()) return;
    Session& s = *it->second;
    s.busy = false;
    if (!s.socket) {  // the client went while its request ran
        sessions_.erase(it);
        checkDrained();
        return;
    }
    reply(s, std::move(r), text);
    if (s.idle.interval() > 0) s.idle.start();
    if (draining_) {
        s.closing = true;
        s.socket->disconnectFromHost();
        return;
    }
    readFrom(id);
}

void VisionServer::forget(quint64 id) {
    auto it = sessions_.find(id);
    if (it == sessions_.end()) return;
    Session& s = *it->second;
    s.idle.stop();
    if (s.socket) {
        s.socket->disconnect(this);
        s.socket->deleteLater();
        s.socket = nullptr;
    }
    if (!s.busy) sessions_.erase(it);  // else when its reply comes back (deliver)
    checkDrained();
}

void VisionServer::drain() {
    if (draining_) return;
    draining_ = true;
    listener_->close();
    for (auto& [id, s] : sessions_) {
        if (s->busy || !s->socket) continue;  // closed once its reply is out
        s->closing = true;
        s->socket->disconnectFromHost();  // sends what is queued, then closes
    }
    checkDrained();
}

void VisionServer::checkDrained() {
    if (!draining_ || drained_emitted_ || !sessions_.empty()) return;
    drained_emitted_ = true;
    emit drained();
}

}  // namespace visguide::server

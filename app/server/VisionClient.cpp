#include "server/VisionClient.h"

#include <QElapsedTimer>
#include <QTcpSocket>
#include <algorithm>

#include "server/ServerProtocol.h"

namespace visguide::server {
namespace {

int remaining(const QElapsedTimer& t, int timeout_ms) {
    return std::max(0, timeout_ms - static_cast<int>(t.elapsed()));
}

}  // namespace

VisionClient::VisionClient() : socket_(std::make_unique<QTcpSocket>()) {}
VisionClient::~VisionClient() = default;

void VisionClient::connectTo(const QString& host, quint16 port, int timeout_ms) {
    buffer_.clear();
    socket_->abort();
    socket_->connectToHost(host, port);
    if (!socket_->waitForConnected(timeout_ms))
        throw VisionClientError("cannot connect to " + host.toStdString() + ":" +
                                std::to_string(port) + ": " + socket_->errorString().toStdString());
}

void VisionClient::connectTo(const std::string& host_port, int timeout_ms) {
    const size_t colon = host_port.rfind(':');
    bool ok = false;
    const unsigned port = colon == std::string::npos
                              ? 0
                              : QString::fromStdString(host_port.substr(colon + 1)).toUInt(&ok);
    if (!ok || port == 0 || port > 65535)
        throw VisionClientError("'" + host_port + "' is not HOST:PORT");
    std::string host = host_port.substr(0, colon);
    if (host.size() > 2 && host.front() == '[' && host.back() == ']')
        host = host.substr(1, host.size() - 2);  // [::1]:PORT
    connectTo(QString::fromStdString(host), static_cast<quint16>(port), timeout_ms);
}

bool VisionClient::connected() const { return socket_->state() == QAbstractSocket::ConnectedState; }

void VisionClient::close() {
    socket_->disconnectFromHost();
    if (socket_->state() != QAbstractSocket::UnconnectedState) socket_->waitForDisconnected(1000);
    buffer_.clear();
}

void VisionClient::sendRaw(const QByteArray& bytes, int timeout_ms) {
    if (!connected()) throw VisionClientError("not connected to the vision server");
    QElapsedTimer t;
    t.start();
    if (socket_->write(bytes) != bytes.size())
        throw VisionClientError("cannot send: " + socket_->errorString().toStdString());
    while (socket_->bytesToWrite() > 0)
        if (!socket_->waitForBytesWritten(remaining(t, timeout_ms)))
            throw VisionClientError("cannot send within " + std::to_string(timeout_ms) +
                                    " ms: " + socket_->errorString().toStdString());
}

std::string VisionClient::readLine(int timeout_ms) {
    QElapsedTimer t;
    t.start();
    // A reply is one line; a line beyond this is not one of the server's.
    constexpr size_t kMaxReplyBytes = 64u << 20;
    while (true) {
        const size_t nl = buffer_.find('\n');
        if (nl != std::string::npos) {
            std::string line = buffer_.substr(0, nl);
            buffer_.erase(0, nl + 1);
            return line;
        }
        if (buffer_.size() > kMaxReplyBytes)
            throw VisionClientError("the server's reply is longer than 64 MiB");
        if (socket_->bytesAvailable() > 0) {
            const QByteArray chunk = socket_->readAll();
            buffer_.append(chunk.constData(), static_cast<size_t>(chunk.size()));
            continue;
        }
        if (socket_->state() != QAbstractSocket::ConnectedState)
            throw VisionClientError("the vision server closed the connection");
        const int left = remaining(t, timeout_ms);
        if (left == 0 || !socket_->waitForReadyRead(left)) {
            if (socket_->bytesAvailable() > 0) continue;
            if (socket_->state() != QAbstractSocket::ConnectedState)
                throw VisionClientError("the vision server closed the connection");
            throw VisionClientError("no reply from the vision server within " +
                                    std::to_string(timeout_ms) + " ms");
        }
    }
}

bool VisionClient::waitForClose(int timeout_ms) {
    QElapsedTimer t;
    t.start();
    while (socket_->state() == QAbstractSocket::ConnectedState) {
        const int left = remaining(t, timeout_ms);
        if (left == 0) return false;
        if (socket_->waitForReadyRead(left)) {
            const QByteArray chunk = socket_->readAll();
            buffer_.append(chunk.constData(), static_cast<size_t>(chunk.size()));
        } else if (socket_->state() == QAbstractSocket::ConnectedState &&
                   remaining(t, timeout_ms) == 0) {
            return false;
        }
    }
    return true;
}

nlohmann::json VisionClient::call(const nlohmann::json& request, int timeout_ms) {
    return exchange(QByteArray::fromStdString(request.dump() + "\n"), timeout_ms);
}

nlohmann::json VisionClient::callWithImage(nlohmann::json request,
                                           const std::string& image_file_bytes, int timeout_ms) {
    request["image_bytes"] = image_file_bytes.size();
    QByteArray bytes = QByteArray::fromStdString(request.dump() + "\n");
    bytes.append(image_file_bytes.data(), static_cast<int>(image_file_bytes.size()));
    return exchange(bytes, timeout_ms);
}

nlohmann::json VisionClient::exchange(const QByteArray& bytes, int timeout_ms) {
    QElapsedTimer t;
    t.start();
    sendRaw(bytes, timeout_ms);
    const std::string line = readLine(remaining(t, timeout_ms));
    nlohmann::json reply = nlohmann::json::parse(line, nullptr, false);
    if (!reply.is_object() || !reply.contains("ok"))
        throw VisionClientError("the vision server's reply is not a JSON reply: " +
                                line.substr(0, 200));
    return reply;
}

std::string VisionClient::callText(nlohmann::json request, int timeout_ms) {
    QElapsedTimer t;
    t.start();
    request["reply"] = "text";
    sendRaw(QByteArray::fromStdString(request.dump() + "\n"), timeout_ms);
    return readLine(remaining(t, timeout_ms));
}

std::array<double, 6> VisionClient::nextPick(bool grab_first, int timeout_ms) {
    nlohmann::json request = {{"cmd", "next_pick"}};
    if (grab_first) request["grab"] = true;
    const std::string line = callText(request, timeout_ms);
    if (const auto pick = parseTextPick(line)) return *pick;
    throw VisionClientError(line.rfind("error ", 0) == 0 ? line.substr(6)
                                                         : "not a pick: " + line.substr(0, 200));
}

}  // namespace visguide::server

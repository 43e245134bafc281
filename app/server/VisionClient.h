#pragma once
// VisionClient: the project's own client of `visguide serve`, blocking, every wait bounded by
// a timeout (QTcpSocket's waitFor* calls; no event loop needed, one client per thread). Used by
// the tests and by whatever drives the server from C++. The protocol: server/ServerProtocol.h.
#include <QString>
#include <array>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

class QTcpSocket;

namespace visguide::server {

// The server could not be reached, did not answer in time, closed the connection, or sent a
// line that is not a JSON reply; what() is one line.
struct VisionClientError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class VisionClient {
  public:
    VisionClient();
    ~VisionClient();
    VisionClient(const VisionClient&) = delete;
    VisionClient& operator=(const VisionClient&) = delete;

    void connectTo(const QString& host, quint16 port, int timeout_ms = 5000);
    // "HOST:PORT" as serve prints it after "listening on".
    void connectTo(const std::string& host_port, int timeout_ms = 5000);
    bool connected() const;
    void close();

    // Sends `request` as one line and returns the reply's JSON (whatever its "ok").
    nlohmann::json call(const nlohmann::json& request, int timeout_ms = 30000);
    // The same with an image file's bytes sent after the line ("image_bytes" set to their
    // count), for a server that does not share the client's file system.
    nlohmann::json callWithImage(nlohmann::json request, const std::string& image_file_bytes,
                                 int timeout_ms = 30000);
    // The same, asking for the text reply ("reply": "text"); the line without its newline.
    std::string callText(nlohmann::json request, int timeout_ms = 30000);
    // {"cmd": "next_pick", "reply": "text"} and its six numbers; VisionClientError carrying the
    // server's message when the reply is an error line.
    std::array<double, 6> nextPick(bool grab_first = false, int timeout_ms = 30000);

    // Raw access, for tests of what a well-behaved client never sends.
    void sendRaw(const QByteArray& bytes, int timeout_ms = 5000);
    std::string readLine(int timeout_ms = 30000);
    // True when the server closes the connection within `timeout_ms`.
    bool waitForClose(int timeout_ms);

  private:
    nlohmann::json exchange(const QByteArray& bytes, int timeout_ms);  // send, read one reply

    std::unique_ptr<QTcpSocket> socket_;
    std::string buffer_;  // bytes read past the last line returned
};

}  // namespace visguide::server

#pragma once
// A running `visguide serve` started by a test on a free port (--port 0), for the tests of the
// server and of its clients (ServeCommandTest, RunServerCommandTest).
#include <QElapsedTimer>
#include <QProcess>
#include <QRegularExpression>
#include <QString>
#include <QStringList>
#include <memory>
#include <string>

// A running `visguide serve`, stopped (killed if need be) when it goes out of scope.
struct Server {
    std::unique_ptr<QProcess> process;
    std::string address;  // HOST:PORT from "listening on HOST:PORT"
    QByteArray early_out;

    ~Server() {
        if (process && process->state() != QProcess::NotRunning) {
            process->kill();
            process->waitForFinished(5000);
        }
    }
    qint64 pid() const { return process->processId(); }
};

inline std::unique_ptr<Server> startServer(const QStringList& args, QString* why) {
    auto s = std::make_unique<Server>();
    s->process = std::make_unique<QProcess>();
    s->process->start(QStringLiteral(VISGUIDE_CLI), QStringList{"serve"} + args);
    if (!s->process->waitForStarted(10000)) {
        *why = "serve did not start";
        return nullptr;
    }
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < 20000) {
        if (s->process->canReadLine()) {
            const QString line = QString::fromUtf8(s->process->readLine()).trimmed();
            const QRegularExpressionMatch m =
                QRegularExpression("^listening on (\\S+:\\d+)$").match(line);
            if (m.hasMatch()) {
                s->address = m.captured(1).toStdString();
                return s;
            }
            s->early_out += line.toUtf8() + "\n";
            continue;
        }
        if (s->process->state() == QProcess::NotRunning) break;
        s->process->waitForReadyRead(200);
    }
    *why = "no 'listening on' line; stdout: " + QString::fromUtf8(s->early_out) +
           " stderr: " + QString::fromUtf8(s->process->readAllStandardError());
    return nullptr;
}

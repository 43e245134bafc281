// `visguide run --server HOST:PORT` (issue 14): the simulated conveyor locating every frame
// through a real `visguide serve` on a free local port, as a robot controller would. The server
// serves the files `run --export-cell DIR` writes (the run's classes and calibration); the run
// through it must give the in-process run's figures on the same seed, leave no frame behind, and
// refuse in one line (exit 2, nothing on stdout) a server it cannot use: none listening, a
// server with other classes or another calibration, a server that answers with errors.
#include <QDir>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTcpServer>
#include <QTemporaryDir>
#include <memory>

#include "CliRunner.h"
#include "ServerProcess.h"
#include "server/VisionClient.h"

using nlohmann::json;
using visguide::server::VisionClient;

namespace {

// `visguide run` with TMPDIR set to `tmp`, so that the folder of frames it owns can be checked.
CliRun runWithTmp(const QStringList& args, const QString& tmp) {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("TMPDIR", tmp);
    return runProgram(QStringLiteral(VISGUIDE_CLI), QStringList{"run"} + args, 300000, env);
}

// A port nothing listens on: one the system just gave and took back.
quint16 closedPort() {
    QTcpServer probe;
    if (!probe.listen(QHostAddress::LocalHost, 0)) return 0;
    const quint16 port = probe.serverPort();
    probe.close();
    return port;
}

}  // namespace

class RunServerCommandTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString cell_, tmp_;
    std::unique_ptr<Server> server_;
    // A short run with touching parts (some skipped for want of a clear grip).
    const QStringList runArgs_{"--parts", "12", "--seed", "3", "--touching", "0.4", "--json"};

    QStringList serveArgs() const {
        return {"--db", cell_ + "/models.db", "--calib", cell_ + "/cal.yml", "--port", "0"};
    }

    // Exit 2, one line on stderr that holds `expected`, nothing on stdout, no frame left.
    void verifyRefused(const CliRun& r, const QString& expected) {
        QVERIFY2(r.code == 2, qPrintable("exit " + QString::number(r.code) + ": " + r.errLine()));
        QCOMPARE(r.errLines(), 1);
        QVERIFY2(r.errLine().contains(expected), qPrintable(r.errLine()));
        QVERIFY2(r.out.isEmpty(), r.out.constData());
        QVERIFY2(QDir(tmp_).entryList(QDir::NoDotAndDotDot | QDir::AllEntries).isEmpty(),
                 qPrintable(QDir(tmp_).entryList(QDir::AllEntries).join(' ')));
    }

  private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        cell_ = dir_.filePath("cell");
        tmp_ = dir_.filePath("tmp");
        QVERIFY(QDir().mkpath(cell_));
        QVERIFY(QDir().mkpath(tmp_));
        CliRun r;
        const QStringList a{"run", "--export-cell", cell_};
        VG_OK(r, a);
        QVERIFY(QFile::exists(cell_ + "/models.db"));
        QVERIFY(QFile::exists(cell_ + "/cal.yml"));
        QString why;
        server_ = startServer(serveArgs(), &why);
        QVERIFY2(server_, qPrintable(why));
    }

    void runThroughServer_givesTheInProcessFigures() {
        const CliRun local = runWithTmp(runArgs_, tmp_);
        QVERIFY2(local.code == 0, qPrintable(local.errLine()));
        const QStringList via =
            runArgs_ + QStringList{"--server", QString::fromStdString(server_->address)};
        const CliRun served = runWithTmp(via, tmp_);
        QVERIFY2(served.code == 0, qPrintable(served.errLine()));
        const json a = json::parse(local.out.toStdString());
        const json b = json::parse(served.out.toStdString());
        for (const char* k : {"parts_seen", "picked", "skipped_no_clear_grip", "missed",
                              "collisions", "grasp_failed", "not_seen", "false_tracks", "images"})
            QVERIFY2(a[k] == b[k],
                     qPrintable(QString("%1: in process %2, through the server %3")
                                    .arg(k, a[k].dump().c_str(), b[k].dump().c_str())));
        QVERIFY(a["vision_server"].is_null());
        QCOMPARE(b["vision_server"], json(server_->address));
        // The run must have something to compare: parts picked and parts skipped.
        QVERIFY2(a["picked"].get<int>() >= 6, a.dump().c_str());
        QVERIFY2(a["skipped_no_clear_grip"].get<int>() >= 1, a.dump().c_str());
        // The server's replies carry 4 decimals of pixels and degrees: the grasps move by less
        // than a micrometre.
        QVERIFY(std::abs(a["grasp_error_mm"]["mean"].get<double>() -
                         b["grasp_error_mm"]["mean"].get<double>()) < 1e-3);
        QVERIFY(std::abs(a["cycle_time_s"].get<double>() - b["cycle_time_s"].get<double>()) < 1e-3);
        // The frames went through files in a folder the run owned, removed at its end.
        QVERIFY2(QDir(tmp_).entryList(QDir::NoDotAndDotDot | QDir::AllEntries).isEmpty(),
                 qPrintable(QDir(tmp_).entryList(QDir::AllEntries).join(' ')));
        // The server did locate them, and the run took its belt reference back at its end.
        VisionClient c;
        c.connectTo(server_->address);
        const json s = c.call({{"cmd", "status"}});
        QVERIFY2(s["images"].get<int>() >= a["images"].get<int>() / 2, s.dump().c_str());
        QVERIFY2(s["reference"].is_null(), s.dump().c_str());
    }

    void unreachableServer_isOneLineExit2() {
        const quint16 port = closedPort();
        QVERIFY(port != 0);
        const CliRun r = runWithTmp(
            runArgs_ + QStringList{"--server", "127.0.0.1:" + QString::number(port)}, tmp_);
        verifyRefused(r, "--server 127.0.0.1:" + QString::number(port));
    }

    void serverAddressThatIsNotHostPort_isOneLineExit2() {
        const CliRun r = runWithTmp(runArgs_ + QStringList{"--server", "localhost"}, tmp_);
        verifyRefused(r, "HOST:PORT");
    }

    void serverWithOtherClasses_isOneLineExit2() {
        // The sample cell's database holds LA too.
        CliRun c;
        const QString cal = dir_.filePath("pairs_cal.yml");
        const QStringList a{"calibrate", "--pairs", samplesCell() + "/calib_pairs.csv", "--out",
                            cal};
        VG_OK(c, a);
        QString why;
        const auto other = startServer(
            {"--db", samplesCell() + "/models.db", "--calib", cal, "--port", "0"}, &why);
        QVERIFY2(other, qPrintable(why));
        const CliRun r = runWithTmp(
            runArgs_ + QStringList{"--server", QString::fromStdString(other->address)}, tmp_);
        verifyRefused(r, "has the classes");
    }

    void serverWithAnotherCalibration_isOneLineExit2() {
        // The run's classes, but to.cam as the sample pairs give it (another plane and scale).
        CliRun c;
        const QString cal = dir_.filePath("pairs_cal2.yml");
        const QStringList a{"calibrate", "--pairs", samplesCell() + "/calib_pairs.csv", "--out",
                            cal};
        VG_OK(c, a);
        QString why;
        const auto other =
            startServer({"--db", cell_ + "/models.db", "--calib", cal, "--port", "0"}, &why);
        QVERIFY2(other, qPrintable(why));
        const CliRun r = runWithTmp(
            runArgs_ + QStringList{"--server", QString::fromStdString(other->address)}, tmp_);
        verifyRefused(r, "another calibration");
    }

    void serverThatAnswersErrors_isOneLineExit2_andTheTokenOpensIt() {
        QString why;
        const auto guarded = startServer(serveArgs() + QStringList{"--token", "s3cret"}, &why);
        QVERIFY2(guarded, qPrintable(why));
        const QString address = QString::fromStdString(guarded->address);
        verifyRefused(runWithTmp(runArgs_ + QStringList{"--server", address}, tmp_), "token");
        const CliRun ok = runWithTmp({"--parts", "3", "--seed", "2", "--json", "--server", address,
                                      "--server-token", "s3cret"},
                                     tmp_);
        QVERIFY2(ok.code == 0, qPrintable(ok.errLine()));
        QVERIFY(json::parse(ok.out.toStdString())["parts_seen"].get<int>() >= 1);
    }

    void exportCell_neverOverwrites() {
        QFile f(cell_ + "/cal.yml");
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray before = f.readAll();
        f.close();
        CliRun r;
        r = vg({"run", "--export-cell", cell_});
        QCOMPARE(r.code, 2);
        QCOMPARE(r.errLines(), 1);
        QVERIFY2(r.errLine().contains("exists"), qPrintable(r.errLine()));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), before);
    }
};

QTEST_GUILESS_MAIN(RunServerCommandTest)
#include "RunServerCommandTest.moc"

#pragma once
// Runs the `visguide` binary (VISGUIDE_CLI) and the sample cell's script from the chain tests.
#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QtTest>
#include <nlohmann/json.hpp>

struct CliRun {
    int code = -1;
    QByteArray out, err;
    QString errLine() const { return QString::fromUtf8(err).trimmed(); }
    // The stderr lines, without empty ones.
    int errLines() const {
        int n = 0;
        for (const QByteArray& l : err.split('\n'))
            if (!l.trimmed().isEmpty()) ++n;
        return n;
    }
};

inline CliRun runProgram(
    const QString& program, const QStringList& args, int timeout_ms = 120000,
    const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment()) {
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(program, args);
    CliRun r;
    if (!p.waitForStarted(10000)) return r;
    if (!p.waitForFinished(timeout_ms)) {
        p.kill();
        p.waitForFinished();
        return r;
    }
    r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

inline CliRun vg(const QStringList& args) { return runProgram(QStringLiteral(VISGUIDE_CLI), args); }

inline QString samplesCell() { return QStringLiteral(VISGUIDE_SAMPLES_DIR) + "/cell"; }

inline QString describe(const CliRun& r, const QStringList& args) {
    return "visguide " + args.join(' ') + " -> exit " + QString::number(r.code) +
           "\nstdout: " + QString::fromUtf8(r.out).left(2000) +
           "\nstderr: " + QString::fromUtf8(r.err).left(2000);
}

#define VG_OK(r, args)                                        \
    do {                                                      \
        r = vg(args);                                         \
        QVERIFY2(r.code == 0, qPrintable(describe(r, args))); \
    } while (0)

// The value after `key ` on the first stdout line that starts with it.
inline QString lineValue(const CliRun& r, const QString& key) {
    for (const QByteArray& l : r.out.split('\n')) {
        const QString s = QString::fromUtf8(l);
        if (s.startsWith(key + ' ')) return s.mid(key.size() + 1).trimmed();
    }
    return {};
}

inline nlohmann::json readJsonFile(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return nullptr;
    return nlohmann::json::parse(f.readAll().toStdString(), nullptr, false);
}

// One row of samples/cell/grips.csv.
struct GripRow {
    QString cls;
    double x_off = 0, y_off = 0, rz_off = 0, z_off = 0;
    QString opening, finger_width, finger_height;
    QString gs() const {
        return QString("%1,%2,%3,%4")
            .arg(x_off, 0, 'g', 12)
            .arg(y_off, 0, 'g', 12)
            .arg(rz_off, 0, 'g', 12)
            .arg(z_off, 0, 'g', 12);
    }
};

inline QList<GripRow> sampleGrips() {
    QList<GripRow> rows;
    QFile f(samplesCell() + "/grips.csv");
    if (!f.open(QIODevice::ReadOnly)) return rows;
    f.readLine();  // header
    while (!f.atEnd()) {
        const QStringList c = QString::fromUtf8(f.readLine()).trimmed().split(',');
        if (c.size() < 8) continue;
        GripRow g;
        g.cls = c[0];
        g.x_off = c[1].toDouble();
        g.y_off = c[2].toDouble();
        g.rz_off = c[3].toDouble();
        g.z_off = c[4].toDouble();
        g.opening = c[5];
        g.finger_width = c[6];
        g.finger_height = c[7];
        rows.push_back(g);
    }
    return rows;
}

// "x_off A, y_off B, rz_off C, z_off D" out of teach-grasp's or models show's line.
inline bool parseGs(const QString& line, double gs[4]) {
    const char* keys[4] = {"x_off", "y_off", "rz_off", "z_off"};
    for (int i = 0; i < 4; ++i) {
        // \b: "z_off" must not match inside "rz_off".
        const QRegularExpressionMatch m =
            QRegularExpression(QString("\\b%1 (-?[0-9.]+)").arg(keys[i])).match(line);
        if (!m.hasMatch()) return false;
        gs[i] = m.captured(1).toDouble();
    }
    return true;
}

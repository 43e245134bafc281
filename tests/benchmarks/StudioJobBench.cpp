// StudioJobBench: how soon the Studio's long jobs show progress and how soon they honour Cancel
// (issue 13: "start at once and honour Cancel within 0.5 s at any size, set-up included; progress
// shows from the first second"). The conveyor page's job (ConveyorRunJob) with PARTS parts, and
// the run page's batch (BatchRunJob) over the sample database, each started and cancelled after a
// delay; prints wall-clock figures. Not a CTest test: the machine it runs on may be loaded.
//   StudioJobBench [PARTS] [CANCEL_AFTER_MS...]   (default 100000 and 300 2000 8000)
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QGuiApplication>
#include <QTemporaryDir>
#include <QTimer>
#include <cstdio>
#include <cstdlib>
#include <type_traits>
#include <vector>

#include "BatchRunJob.h"
#include "ConveyorRunJob.h"
#include "ConveyorRunRequest.h"
#include "StudioSession.h"

using namespace visguide::ui;

namespace {

struct Figures {
    qint64 first_sign_ms = -1;    // started() to the first progress (or frame) the GUI receives
    qint64 cancel_ms = -1;        // cancel() to finished()
    qint64 first_setup_ms = -1;   // conveyor: started() to the first set-up report
    qint64 first_layout_ms = -1;  // conveyor: ... to the first count of parts laid out
    int laid_out = 0;             // conveyor: parts laid out by the last report
    bool cancelled = false;
};

// Starts a job with `start`, cancels it `after_ms` later, and waits for finished().
template <typename Job, typename Start>
Figures measure(Job* job, Start start, int after_ms) {
    Figures f;
    QElapsedTimer since_start, since_cancel;
    QEventLoop loop;
    auto sign = [&] {
        if (f.first_sign_ms < 0) f.first_sign_ms = since_start.elapsed();
    };
    auto c1 = QObject::connect(job, &Job::progress, sign);
    QMetaObject::Connection c3;
    if constexpr (std::is_same_v<Job, ConveyorRunJob>)
        c3 = QObject::connect(job, &ConveyorRunJob::setupProgress, [&](int done, int total) {
            f.laid_out = done;
            if (f.first_setup_ms < 0) f.first_setup_ms = since_start.elapsed();
            if (total > 0 && f.first_layout_ms < 0) f.first_layout_ms = since_start.elapsed();
        });
    auto c2 = QObject::connect(job, &Job::finished, [&](bool) {
        f.cancel_ms = since_cancel.isValid() ? since_cancel.elapsed() : -1;
        loop.quit();
    });
    since_start.start();
    start();
    QTimer::singleShot(after_ms, [&] {
        since_cancel.start();
        job->cancel();
    });
    loop.exec();
    QObject::disconnect(c1);
    QObject::disconnect(c2);
    QObject::disconnect(c3);
    return f;
}

}  // namespace

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    const int parts = argc > 1 ? std::atoi(argv[1]) : 100000;
    std::vector<int> delays;
    for (int i = 2; i < argc; ++i) delays.push_back(std::atoi(argv[i]));
    if (delays.empty()) delays = {300, 2000, 8000};
    if (parts < 1) {
        std::fprintf(stderr, "usage: StudioJobBench [PARTS] [CANCEL_AFTER_MS...]\n");
        return 2;
    }
    ConveyorRunJob conveyor;
    for (int d : delays) {
        ConveyorRunRequest r;
        r.parts = parts;
        r.pace = 0;
        const Figures f = measure(
            &conveyor, [&] { conveyor.start(r); }, d);
        std::printf(
            "conveyor %6d parts, cancel after %5d ms: first set-up report %5lld ms (parts laid "
            "out %5lld ms; %6d by the cancel), first run progress %5lld ms, cancel honoured in "
            "%5lld ms (%s)\n",
            parts, d, f.first_setup_ms, f.first_layout_ms, f.laid_out, f.first_sign_ms, f.cancel_ms,
            conveyor.outcome().cancelled ? "cancelled" : qPrintable(conveyor.outcome().error));
        std::fflush(stdout);
    }
    QTemporaryDir dir;
    const QString db = dir.filePath("models.db");
    QFile::copy(QStringLiteral(VISGUIDE_SAMPLES_DIR) + "/cell/models.db", db);
    QFile(db).setPermissions(QFile::ReadOwner | QFile::WriteOwner);
    StudioSession session(db);
    BatchRunJob batch(&session);
    for (int d : delays) {
        BatchRequest r;
        r.scenes = 1000;
        const Figures f = measure(
            &batch, [&] { batch.start(r); }, d);
        std::printf(
            "batch    %6d scenes, cancel after %5d ms: first progress %6lld ms, "
            "cancel honoured in %6lld ms (%s)\n",
            r.scenes, d, f.first_sign_ms, f.cancel_ms,
            batch.outcome().cancelled ? "cancelled" : qPrintable(batch.outcome().error));
        std::fflush(stdout);
    }
    return 0;
}

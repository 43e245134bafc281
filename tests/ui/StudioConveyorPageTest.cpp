// The Studio's live conveyor page (issue 6) through its real widgets: the run page's button
// brings it up, a short fast run started with a click plays frames into the page's camera view
// while the GUI thread keeps ticking, the counters shown at the end are the RunReport's, Cancel
// stops a long run, real-time play holds frames to belt time, and a bad setting is refused with
// a message. Screenshots go to VISGUIDE_BINARY_DIR/screenshots/ for review.
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include "ConveyorRunJob.h"
#include "StudioSession.h"
#include "models/ConveyorCounterModel.h"
#include "widgets/CameraView.h"
#include "widgets/ConveyorPage.h"
#include "widgets/MainWindow.h"
#include "widgets/RunPage.h"

using namespace visguide;
using namespace visguide::ui;

class StudioConveyorPageTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::unique_ptr<StudioSession> s_;
    std::unique_ptr<MainWindow> w_;

    ConveyorPage* page() const { return w_->conveyorPage(); }
    void setPace(double pace) {
        QComboBox* b = page()->paceBox();
        b->setCurrentIndex(b->findData(pace));
        QCOMPARE(page()->request().pace, pace);
    }
    void typeInto(QAbstractSpinBox* box, const QString& text) {
        box->setFocus();
        box->selectAll();
        QTest::keyClicks(box, text);
        QTest::keyClick(box, Qt::Key_Tab);
    }
    // The value the counter table shows, and its raw number.
    QString shown(ConveyorCounterModel::Counter c) const {
        return page()
            ->counterTable()
            ->model()
            ->index(c, ConveyorCounterModel::Value)
            .data()
            .toString();
    }
    double raw(ConveyorCounterModel::Counter c) const {
        return page()
            ->counterTable()
            ->model()
            ->index(c, ConveyorCounterModel::Value)
            .data(Qt::UserRole)
            .toDouble();
    }
    void shot(const QString& name) {
        const QString dir = QStringLiteral(VISGUIDE_BINARY_DIR) + "/screenshots";
        QDir().mkpath(dir);
        QCoreApplication::processEvents();
        QVERIFY(w_->grab().save(dir + "/studio-" + name + ".png"));
    }

  private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        // Settings of this run only: the pages remember what a run chose (jog step, conveyor
        // settings), and a previous run's choices must not change this one.
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir_.filePath("config"));
        QVERIFY(dir_.isValid());
        s_ = std::make_unique<StudioSession>(dir_.filePath("models.db"));
        w_ = std::make_unique<MainWindow>(s_.get());
        w_->resize(1600, 1000);
        w_->show();
        QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
    }

    void runPage_conveyorButton_bringsUpTheConveyorPage() {
        auto* dock = w_->findChild<QDockWidget*>("conveyorDock");
        QVERIFY(dock);
        QVERIFY(!dock->isVisible());  // out of the way of teaching until asked for
        w_->showPage("run");
        QTest::mouseClick(w_->runPage()->conveyorButton(), Qt::LeftButton);
        QVERIFY(dock->isVisible());
        QVERIFY(page()->isVisible());
        QVERIFY(page()->startButton()->isEnabled());
        QVERIFY(!page()->cancelButton()->isEnabled());
    }

    // Issue 13: the first run starts at once -- the sample cell still being built (since the page
    // was shown), the bar says so -- and Cancel is honoured during that set-up, not after it.
    void firstRun_cellStillBuilding_showsIt_cancelHonouredAtOnce_issue13() {
        setPace(0.0);
        QSignalSpy setup(page()->job(), &ConveyorRunJob::setupProgress);
        QSignalSpy done(page()->job(), &ConveyorRunJob::finished);
        QTest::mouseClick(page()->startButton(), Qt::LeftButton);
        QVERIFY(page()->job()->isRunning());
        QVERIFY(page()->cancelButton()->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(!setup.isEmpty(), 5000);
        if (setup.first().at(1).toInt() != 0)
            QSKIP("the sample cell was built before the run started (a fast machine)");
        QCOMPARE(page()->progressBar()->maximum(), 0);  // busy: no count while building
        QVERIFY(page()->progressBar()->format().contains("sample cell"));
        QElapsedTimer clock;
        clock.start();
        QTest::mouseClick(page()->cancelButton(), Qt::LeftButton);
        // The build takes seconds (8.5 s on this machine under load); the wait for it is cut
        // short. A generous bound, for a loaded machine: StudioJobBench measures it.
        QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 3000);
        qInfo("cancel during the cell's build honoured in %lld ms", clock.elapsed());
        QVERIFY(page()->job()->outcome().cancelled);
        QVERIFY(!page()->job()->isRunning());
        QVERIFY(page()->startButton()->isEnabled());
        QVERIFY(page()->progressBar()->maximum() > 0);  // no busy bar left behind
    }

    // Issue 13: 100,000 parts -- minutes of laying out the belt before the first image -- show
    // that set-up as it goes, and Cancel is honoured in the middle of it.
    void hugeRun_layingOutShownAsItGoes_cancelHonouredDuringIt_issue13() {
        page()->partsBox()->setValue(100000);
        setPace(0.0);
        QSignalSpy setup(page()->job(), &ConveyorRunJob::setupProgress);
        QSignalSpy done(page()->job(), &ConveyorRunJob::finished);
        QElapsedTimer clock;
        clock.start();
        QTest::mouseClick(page()->startButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!setup.isEmpty() && setup.last().at(1).toInt() == 100000, 30000);
        const qint64 shown = clock.elapsed();
        QVERIFY(page()->progressBar()->format().contains("Laying out"));
        QCOMPARE(page()->progressBar()->maximum(), 100000);
        QTRY_VERIFY_WITH_TIMEOUT(setup.count() >= 3, 10000);  // it counts up as it goes
        QVERIFY(setup.last().at(0).toInt() > setup.first().at(0).toInt());
        QVERIFY(done.isEmpty());
        clock.restart();
        QTest::mouseClick(page()->cancelButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 3000);
        qInfo(
            "100000 parts: laying out shown after %lld ms, %d parts laid out, cancel honoured "
            "in %lld ms",
            shown, setup.last().at(0).toInt(), clock.elapsed());
        QVERIFY(page()->job()->outcome().cancelled);
        QVERIFY(page()->messageLabel()->text().startsWith("Cancelled"));
    }

    void badSetting_isRefusedWithMessage() {
        QSignalSpy done(page()->job(), &ConveyorRunJob::finished);
        QSignalSpy started(page()->job(), &ConveyorRunJob::started);
        typeInto(page()->beltSpeedBox(), "0");
        QCOMPARE(page()->beltSpeedBox()->value(), 0.0);
        QTest::mouseClick(page()->startButton(), Qt::LeftButton);
        QCOMPARE(done.count(), 1);  // at once, on the GUI thread: nothing was started
        QCOMPARE(started.count(), 0);
        QVERIFY(!done.first().first().toBool());
        QVERIFY(!page()->job()->isRunning());
        QVERIFY2(page()->messageLabel()->text().startsWith("Refused: Belt speed"),
                 qPrintable(page()->messageLabel()->text()));
        QVERIFY(page()->startButton()->isEnabled());
        typeInto(page()->beltSpeedBox(), "100");
        QCOMPARE(page()->beltSpeedBox()->value(), 100.0);
    }

    void fastRun_playsFramesLive_countersEqualTheReport() {
        page()->partsBox()->setValue(8);
        page()->seedBox()->setValue(3);
        page()->touchingBox()->setValue(0.5);
        setPace(0.0);
        QSignalSpy frames(page()->job(), &ConveyorRunJob::frameReady);
        QSignalSpy tallies(page()->job(), &ConveyorRunJob::tallyChanged);
        QSignalSpy done(page()->job(), &ConveyorRunJob::finished);
        // A GUI that freezes does not tick: count timer events while the run goes on.
        int ticks = 0;
        QTimer timer;
        connect(&timer, &QTimer::timeout, [&ticks] { ++ticks; });
        timer.start(5);
        QTest::mouseClick(page()->startButton(), Qt::LeftButton);
        QVERIFY(page()->job()->isRunning());
        QVERIFY(!page()->startButton()->isEnabled());
        QVERIFY(page()->cancelButton()->isEnabled());
        // The first run also builds the cell (training and teaching three classes).
        QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 120000);
        timer.stop();
        const ConveyorOutcome& o = page()->job()->outcome();
        QVERIFY2(done.first().first().toBool(), qPrintable(o.error));
        const RunReport& r = o.report;
        qInfo(
            "8 parts: %d picked, %d collisions, %d grasp failed, %d skipped, %d missed, %d images; "
            "%d frames shown of %d image events; %d GUI ticks; speed-up %.1f",
            r.picked, r.collisions, r.grasp_failed, r.skipped_no_clear_grip, r.missed, r.images,
            o.frames_shown, o.images_seen, ticks, r.sim_speedup);
        QVERIFY2(ticks >= 10, qPrintable(QString::number(ticks)));

        // Frames reached the page's camera view, each one the cell's full camera image.
        QVERIFY(frames.count() >= 1);
        QCOMPARE(frames.count(), o.frames_shown);
        QCOMPARE(page()->framesShown(), o.frames_shown);
        QVERIFY(o.frames_shown <= o.images_seen && o.images_seen <= r.images);
        QCOMPARE(page()->cameraView()->image().size(), QSize(1280, 1024));
        int instances = 0, withGrip = 0, blocked = 0, crossed = 0, fingers = 0;
        for (const QList<QVariant>& args : frames) {
            const auto f = args.first().value<ConveyorFrame>();
            QVERIFY(!f.image.isNull());
            QCOMPARE(f.overlay.instances.size(), f.instances);
            instances += f.instances;
            withGrip += f.with_grip;
            blocked += f.no_clear_grip;
            fingers += f.overlay.fingers.size();
            for (const auto& inst : f.overlay.instances) crossed += inst.blocked ? 1 : 0;
        }
        QVERIFY(instances > 0);
        QCOMPARE(fingers, 2 * withGrip);  // the chosen grip's two fingerprints
        // Drawn where the cell tested them: a chosen grip's finger windows cover only belt, so
        // the frame is belt-bright under every fingerprint drawn (the parts image dark).
        int fingersOnBelt = 0;
        for (const QList<QVariant>& args : frames) {
            const auto f = args.first().value<ConveyorFrame>();
            const QImage grey = f.image.convertToFormat(QImage::Format_Grayscale8);
            int darkest = 255, brightest = 0;
            for (int v = 0; v < grey.height(); ++v)
                for (int u = 0; u < grey.width(); ++u) {
                    darkest = std::min<int>(darkest, grey.constScanLine(v)[u]);
                    brightest = std::max<int>(brightest, grey.constScanLine(v)[u]);
                }
            for (const auto& finger : f.overlay.fingers) {
                const QPoint c = finger.corners_px.boundingRect().center().toPoint();
                QVERIFY(grey.rect().contains(c));
                const int level = grey.constScanLine(c.y())[c.x()];
                QVERIFY2(level > (darkest + brightest) / 2,
                         qPrintable(QStringLiteral("finger at %1, %2 on grey %3 (frame %4..%5)")
                                        .arg(c.x())
                                        .arg(c.y())
                                        .arg(level)
                                        .arg(darkest)
                                        .arg(brightest)));
                ++fingersOnBelt;
            }
        }
        QCOMPARE(fingersOnBelt, fingers);
        QCOMPARE(crossed, blocked);  // every "no clear grip" drawn crossed out
        const auto last = frames.last().first().value<ConveyorFrame>();
        QCOMPARE(page()->cameraView()->overlay().instances.size(), last.overlay.instances.size());

        // The live tally reached the counters and agrees with the report...
        QVERIFY(tallies.count() >= 1);
        const auto tally = tallies.last().first().value<CellTally>();
        QCOMPARE(tally.picked, r.picked);
        QCOMPARE(tally.collisions, r.collisions);
        QCOMPARE(tally.grasp_failed, r.grasp_failed);
        // ...and the table shows the whole report.
        QCOMPARE(shown(ConveyorCounterModel::Picked), QString::number(r.picked));
        QCOMPARE(shown(ConveyorCounterModel::Images), QString::number(r.images));
        QCOMPARE(int(raw(ConveyorCounterModel::Grasps)), tally.grasps);
        QCOMPARE(int(raw(ConveyorCounterModel::Collisions)), r.collisions);
        QCOMPARE(int(raw(ConveyorCounterModel::GraspFailed)), r.grasp_failed);
        QCOMPARE(int(raw(ConveyorCounterModel::Parts)), 8);
        QCOMPARE(int(raw(ConveyorCounterModel::Skipped)), r.skipped_no_clear_grip);
        QCOMPARE(int(raw(ConveyorCounterModel::Missed)), r.missed);
        QCOMPARE(int(raw(ConveyorCounterModel::NotSeen)), r.not_seen);
        QCOMPARE(raw(ConveyorCounterModel::PicksPerMin), r.picks_per_min);
        QCOMPARE(raw(ConveyorCounterModel::CycleTime), r.cycle_time_s);
        QCOMPARE(raw(ConveyorCounterModel::SimSpeedup), r.sim_speedup);
        QCOMPARE(shown(ConveyorCounterModel::PicksPerMin),
                 QString::number(r.picks_per_min, 'f', 1));
        QCOMPARE(r.picked + r.collisions + r.grasp_failed + r.skipped_no_clear_grip + r.missed +
                     r.not_seen,
                 8);
        QVERIFY(r.picked > 0);
        QCOMPARE(page()->progressBar()->value(), page()->progressBar()->maximum());
        QVERIFY2(page()->messageLabel()->text().startsWith("Done:"),
                 qPrintable(page()->messageLabel()->text()));
        QVERIFY(page()->messageLabel()->text().contains(QStringLiteral("%1 picked").arg(r.picked)));
        QVERIFY(page()->startButton()->isEnabled());
        QVERIFY(!page()->cancelButton()->isEnabled());
        shot("conveyor-done");
    }

    void withoutClearGripTest_everyInstanceTakesGripOneUnchecked() {
        page()->partsBox()->setValue(6);
        page()->seedBox()->setValue(4);
        page()->clearGripBox()->setChecked(false);
        setPace(0.0);
        QVERIFY(!page()->request().clear_grip_test);
        QSignalSpy frames(page()->job(), &ConveyorRunJob::frameReady);
        QSignalSpy done(page()->job(), &ConveyorRunJob::finished);
        QTest::mouseClick(page()->startButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 60000);
        page()->clearGripBox()->setChecked(true);
        QVERIFY2(done.first().first().toBool(), qPrintable(page()->job()->outcome().error));
        QVERIFY(frames.count() >= 1);
        int decided = 0;
        for (const QList<QVariant>& args : frames) {
            const auto f = args.first().value<ConveyorFrame>();
            QCOMPARE(f.no_clear_grip, 0);
            for (const auto& inst : f.overlay.instances) {
                QVERIFY(!inst.blocked);
                if (!inst.picked) continue;
                ++decided;
                QVERIFY2(inst.label.endsWith("grip 1 unchecked"), qPrintable(inst.label));
            }
            for (const auto& finger : f.overlay.fingers) QVERIFY(!finger.visible);  // drawn grey
        }
        QVERIFY(decided > 0);
        QCOMPARE(int(raw(ConveyorCounterModel::Skipped)), 0);
    }

    void cancel_stopsALongRunPromptly() {
        page()->partsBox()->setValue(5000);
        setPace(0.0);
        QSignalSpy frames(page()->job(), &ConveyorRunJob::frameReady);
        QSignalSpy progress(page()->job(), &ConveyorRunJob::progress);
        QSignalSpy done(page()->job(), &ConveyorRunJob::finished);
        QTest::mouseClick(page()->startButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(frames.count() >= 2, 60000);
        QElapsedTimer clock;
        clock.start();
        QTest::mouseClick(page()->cancelButton(), Qt::LeftButton);
        // 5,000 parts take minutes even fast; a cancel that did not stop the cell times out.
        QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 5000);
        qInfo("cancel took %lld ms", clock.elapsed());
        QVERIFY(!done.first().first().toBool());
        const ConveyorOutcome& o = page()->job()->outcome();
        QVERIFY(o.cancelled);
        QVERIFY(o.tally.images >= 2);
        QVERIFY(progress.isEmpty() ||
                progress.last().at(0).toInt() < progress.last().at(1).toInt());
        QVERIFY(!page()->counters()->hasReport());
        QCOMPARE(int(raw(ConveyorCounterModel::Images)), o.tally.images);  // the run so far
        QVERIFY2(page()->messageLabel()->text().startsWith("Cancelled"),
                 qPrintable(page()->messageLabel()->text()));
        QVERIFY(page()->startButton()->isEnabled());
        QVERIFY(!page()->job()->isRunning());
    }

    void realTime_holdsFramesToBeltTime_andCancelsInTheWait() {
        page()->partsBox()->setValue(200);
        setPace(1.0);
        QSignalSpy started(page()->job(), &ConveyorRunJob::started);
        QSignalSpy frames(page()->job(), &ConveyorRunJob::frameReady);
        QSignalSpy done(page()->job(), &ConveyorRunJob::finished);
        QElapsedTimer clock;
        clock.start();  // the cell is built already: belt time 0 is about now
        QTest::mouseClick(page()->startButton(), Qt::LeftButton);
        QCOMPARE(started.count(), 1);
        QTRY_VERIFY_WITH_TIMEOUT(frames.count() >= 2, 20000);
        const double wall_s = clock.elapsed() / 1000.0;
        const auto f = frames.last().first().value<ConveyorFrame>();
        qInfo("real time: frame at belt time %.2f s shown after %.2f s", f.t_s, wall_s);
        // Unpaced, the cell runs many times faster than its belt; paced, no frame comes early.
        QVERIFY2(f.t_s <= wall_s + 0.05,
                 qPrintable(QStringLiteral("belt %1 s, wall %2 s").arg(f.t_s).arg(wall_s)));
        QTest::mouseClick(page()->cancelButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 5000);
        QVERIFY(page()->job()->outcome().cancelled);
        shot("conveyor-realtime");
    }
};

QTEST_MAIN(StudioConveyorPageTest)
#include "StudioConveyorPageTest.moc"

// The widget-free parts of the Studio's live conveyor page: the settings' refusals, the pacing
// by belt time (RunPacer), the frame throttle (FrameThrottle) and the counter model
// (ConveyorCounterModel), without a cell or a window.
#include <QAbstractItemModelTester>
#include <QSignalSpy>
#include <QtTest>

#include "ConveyorRunRequest.h"
#include "FrameThrottle.h"
#include "RunPacer.h"
#include "models/ConveyorCounterModel.h"

using namespace visguide;
using namespace visguide::ui;
using namespace std::chrono_literals;

class StudioConveyorLiveTest : public QObject {
    Q_OBJECT
  private slots:
    void request_badSetting_isRefusedNamingIt_data() {
        QTest::addColumn<QString>("field");
        QTest::addColumn<double>("value");
        QTest::addColumn<QString>("named");
        QTest::newRow("no parts") << "parts" << 0.0 << "Parts";
        QTest::newRow("belt stopped") << "belt" << 0.0 << "Belt speed";
        QTest::newRow("belt too fast") << "belt" << 2000.5 << "Belt speed";
        QTest::newRow("touching above 1") << "touching" << 1.5 << "Touching share";
        QTest::newRow("touching negative") << "touching" << -0.1 << "Touching share";
        QTest::newRow("calibration error negative") << "calib" << -1.0 << "Calibration error";
        QTest::newRow("calibration error above 50") << "calib" << 51.0 << "Calibration error";
        QTest::newRow("pace negative") << "pace" << -1.0 << "pace";
    }
    void request_badSetting_isRefusedNamingIt() {
        QFETCH(QString, field);
        QFETCH(double, value);
        QFETCH(QString, named);
        ConveyorRunRequest r;
        QVERIFY(r.problem().isEmpty());
        if (field == "parts") r.parts = int(value);
        if (field == "belt") r.belt_speed_mm_s = value;
        if (field == "touching") r.touching_share = value;
        if (field == "calib") r.calib_error_mm = value;
        if (field == "pace") r.pace = value;
        QVERIFY2(r.problem().contains(named), qPrintable(r.problem()));
    }

    void request_cellConfig_carriesEverySetting() {
        ConveyorRunRequest r;
        r.parts = 17;
        r.seed = 9;
        r.belt_speed_mm_s = 140;
        r.touching_share = 0.35;
        r.clear_grip_test = false;
        r.servo = ServoStructure::EndpointClosedLoop;
        r.calib_error_mm = 3.5;
        const PickingCellConfig c = r.cellConfig();
        QCOMPARE(c.parts, 17);
        QCOMPARE(c.seed, 9u);
        QCOMPARE(c.belt_speed_mm_s, 140.0);
        QCOMPARE(c.touching_share, 0.35);
        QCOMPARE(c.clear_grip_test, false);
        QVERIFY(c.servo == ServoStructure::EndpointClosedLoop);
        QCOMPARE(c.calib_error_mm, 3.5);
    }

    void pacer_holdsEventUntilBeltTimeOverPace_data() {
        QTest::addColumn<double>("pace");
        QTest::addColumn<double>("t_s");
        QTest::addColumn<double>("elapsed_s");
        QTest::addColumn<double>("expected_delay_s");
        QTest::newRow("fast: never held") << 0.0 << 30.0 << 0.0 << 0.0;
        QTest::newRow("real time, early") << 1.0 << 2.0 << 0.5 << 1.5;
        QTest::newRow("real time, due") << 1.0 << 2.0 << 2.0 << 0.0;
        QTest::newRow("real time, late: no wait, no catching up") << 1.0 << 2.0 << 5.0 << 0.0;
        QTest::newRow("10x, early") << 10.0 << 2.0 << 0.1 << 0.1;
        QTest::newRow("10x, late") << 10.0 << 2.0 << 0.3 << 0.0;
        QTest::newRow("belt time 0") << 1.0 << 0.0 << 0.0 << 0.0;
    }
    void pacer_holdsEventUntilBeltTimeOverPace() {
        QFETCH(double, pace);
        QFETCH(double, t_s);
        QFETCH(double, elapsed_s);
        QFETCH(double, expected_delay_s);
        RunPacer pacer(pace);
        const auto t0 = RunPacer::Clock::now();
        pacer.start(t0);
        const auto now = t0 + std::chrono::duration_cast<RunPacer::Clock::duration>(
                                  std::chrono::duration<double>(elapsed_s));
        const double delay = std::chrono::duration<double>(pacer.delayFor(t_s, now)).count();
        QVERIFY2(qAbs(delay - expected_delay_s) < 1e-6, qPrintable(QString::number(delay)));
    }

    void throttle_admitsAtMostRateAndInFlight() {
        FrameThrottle th(20, 2);
        QCOMPARE(std::chrono::duration<double>(th.interval()).count(), 0.05);
        const auto t0 = FrameThrottle::Clock::now();
        QVERIFY(th.admit(t0));          // the first frame always
        QVERIFY(!th.admit(t0 + 10ms));  // sooner than 1/20 s
        QVERIFY(th.admit(t0 + 50ms));
        QCOMPARE(th.inFlight(), 2);
        QVERIFY(!th.admit(t0 + 200ms));  // two still waiting in the GUI's queue
        th.delivered();
        QVERIFY(th.admit(t0 + 210ms));
        QVERIFY(!th.admit(t0 + 300ms));
        th.delivered();
        th.delivered();
        QCOMPARE(th.inFlight(), 0);
        th.force(t0 + 300ms);  // the run's last frame, whatever the rate
        QCOMPARE(th.inFlight(), 1);
        QVERIFY(!th.admit(t0 + 320ms));  // and it counts for the interval
    }

    void counters_liveThenReport() {
        ConveyorCounterModel m;
        QAbstractItemModelTester tester(&m, QAbstractItemModelTester::FailureReportingMode::QtTest);
        QCOMPARE(m.rowCount(), int(ConveyorCounterModel::CounterCount));
        QCOMPARE(m.columnCount(), 2);
        auto shown = [&](ConveyorCounterModel::Counter c) {
            return m.index(c, ConveyorCounterModel::Value).data().toString();
        };
        auto raw = [&](ConveyorCounterModel::Counter c) {
            return m.index(c, ConveyorCounterModel::Value).data(Qt::UserRole);
        };
        QSignalSpy changed(&m, &QAbstractItemModel::dataChanged);
        CellTally t;
        t.images = 7;
        t.grasps = 5;
        t.picked = 3;
        t.collisions = 1;
        t.grasp_failed = 1;
        m.setTally(t);
        QCOMPARE(changed.count(), 1);
        QCOMPARE(shown(ConveyorCounterModel::Images), QStringLiteral("7"));
        QCOMPARE(shown(ConveyorCounterModel::Picked), QStringLiteral("3"));
        QCOMPARE(raw(ConveyorCounterModel::Collisions).toInt(), 1);
        QCOMPARE(raw(ConveyorCounterModel::GraspFailed).toInt(), 1);
        QVERIFY(!raw(ConveyorCounterModel::Skipped).isValid());  // the report's, not known yet
        QCOMPARE(shown(ConveyorCounterModel::PicksPerMin), QStringLiteral("\u2013"));

        RunReport r;
        r.parts = 12;
        r.images = 9;  // the report also counts the empty-belt images
        r.picked = 3;
        r.collisions = 1;
        r.grasp_failed = 1;
        r.skipped_no_clear_grip = 4;
        r.missed = 2;
        r.not_seen = 1;
        r.picks_per_min = 21.25;
        r.cycle_time_s = 1.234;
        r.sim_speedup = 14.56;
        m.setReport(r);
        QVERIFY(m.hasReport());
        QCOMPARE(raw(ConveyorCounterModel::Images).toInt(), 9);
        QCOMPARE(raw(ConveyorCounterModel::Grasps).toInt(), 5);
        QCOMPARE(raw(ConveyorCounterModel::Skipped).toInt(), 4);
        QCOMPARE(raw(ConveyorCounterModel::Missed).toInt(), 2);
        QCOMPARE(raw(ConveyorCounterModel::PicksPerMin).toDouble(), 21.25);
        QCOMPARE(shown(ConveyorCounterModel::CycleTime), QStringLiteral("1.23"));
        QCOMPARE(shown(ConveyorCounterModel::SimSpeedup), QStringLiteral("14.6"));
        QCOMPARE(
            m.index(ConveyorCounterModel::Skipped, ConveyorCounterModel::Name).data().toString(),
            QStringLiteral("Skipped (no clear grip)"));

        m.clear();
        QVERIFY(!m.hasReport());
        QCOMPARE(raw(ConveyorCounterModel::Picked).toInt(), 0);
        QVERIFY(!raw(ConveyorCounterModel::Missed).isValid());
    }
};

QTEST_GUILESS_MAIN(StudioConveyorLiveTest)
#include "StudioConveyorLiveTest.moc"

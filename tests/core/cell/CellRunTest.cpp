// A short conveyor run end to end: the counters add up, the clear-grip test keeps collisions at
// zero, and the same seed gives the same run.
#include <QtTest>

#include "cell/PickingCell.h"
#include "cell/SampleCell.h"
#include "store/ModelDatabase.h"

using namespace visguide;

namespace {
const SampleCell& sampleCell() {
    static const SampleCell cell = SampleCell::build({"COIN", "TE", "LIG"});
    return cell;
}

int tally(const RunReport& r) {
    return r.picked + r.collisions + r.grasp_failed + r.skipped_no_clear_grip + r.missed +
           r.not_seen;
}
}  // namespace

class CellRunTest : public QObject {
    Q_OBJECT
  private slots:
    void shortRun_countersAddUp_andClearGripAvoidsCollisions() {
        PickingCellConfig cfg;
        cfg.parts = 30;
        cfg.seed = 3;
        cfg.touching_share = 0.4;
        RunReport r = PickingCell(sampleCell(), cfg).run();
        qInfo(
            "seen %d picked %d skipped %d missed %d collisions %d failed %d not seen %d, "
            "error mean %.2f max %.2f mm, %.1f picks/min, speed-up %.1f",
            r.parts_seen, r.picked, r.skipped_no_clear_grip, r.missed, r.collisions, r.grasp_failed,
            r.not_seen, r.grasp_error_mean_mm, r.grasp_error_max_mm, r.picks_per_min,
            r.sim_speedup);
        QCOMPARE(tally(r), 30);
        QCOMPARE(r.collisions, 0);
        QVERIFY(r.parts_seen >= 27);
        QVERIFY(r.picked >= 15);
        QVERIFY(r.grasp_error_max_mm < cfg.grasp_tolerance_mm);
        QVERIFY(r.images > 0);
        // Reproducible from the seed.
        const RunReport again = PickingCell(sampleCell(), cfg).run();
        QCOMPARE(again.picked, r.picked);
        QCOMPARE(again.skipped_no_clear_grip, r.skipped_no_clear_grip);
        QCOMPARE(again.grasp_error_max_mm, r.grasp_error_max_mm);
    }

    void fastBelt_completesAndReportsWhatTheArmCouldNotFollow_issue12() {
        // 500 mm/s is a valid belt speed the arm cannot keep up with: the run aborted with a
        // reach error (the servo followed a part out of the joint range, the depart left the
        // reach). Now such picks are missed and the run reports them.
        PickingCellConfig cfg;
        cfg.parts = 20;
        cfg.seed = 1;
        cfg.belt_speed_mm_s = 500;
        const RunReport r = PickingCell(sampleCell(), cfg).run();
        qInfo("500 mm/s: seen %d picked %d missed %d failed %d collisions %d", r.parts_seen,
              r.picked, r.missed, r.grasp_failed, r.collisions);
        QCOMPARE(tally(r), 20);
        QCOMPARE(r.collisions, 0);
        QVERIFY(r.missed > 0);
    }

    void liveEvents_reportEveryImageAndGrasp_withTalliesMatchingTheReport() {
        PickingCellConfig cfg;
        cfg.parts = 20;
        cfg.seed = 5;
        cfg.touching_share = 0.3;
        int image_events = 0, grasp_events = 0, picked_events = 0, instances = 0;
        CellTally last;
        cfg.on_event = [&](const CellEvent& ev) {
            if (ev.kind == CellEvent::Kind::Image) {
                ++image_events;
                QVERIFY(!ev.image.empty());
                QCOMPARE(ev.grips.size(), ev.instances.size());
                instances += static_cast<int>(ev.instances.size());
            } else {
                ++grasp_events;
                picked_events += ev.outcome == "picked" ? 1 : 0;
                QVERIFY(!ev.outcome.empty());
            }
            QVERIFY(ev.tally.picked >= last.picked && ev.tally.images >= last.images);
            last = ev.tally;
        };
        const RunReport r = PickingCell(sampleCell(), cfg).run();
        QVERIFY(image_events > 0 && image_events <= r.images);
        QVERIFY(instances > 0);
        QVERIFY(grasp_events >= r.picked);
        QCOMPARE(picked_events, r.picked);
        QCOMPARE(last.picked, r.picked);
        QCOMPARE(last.collisions, r.collisions);
    }

    void shortRun_withoutClearGrip_touchingPartsCollide() {
        PickingCellConfig cfg;
        cfg.parts = 30;
        cfg.seed = 3;
        cfg.touching_share = 0.6;
        cfg.clear_grip_test = false;
        const RunReport r = PickingCell(sampleCell(), cfg).run();
        QCOMPARE(tally(r), 30);
        QCOMPARE(r.skipped_no_clear_grip, 0);
        QVERIFY2(r.collisions > 0, qPrintable(QString::number(r.collisions)));
    }

    void databaseClasses_runWithTheSameGraspTruth() {
        // The classes as `visguide run --db` takes them: through a model database file.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const std::string path = dir.filePath("models.db").toStdString();
        {
            ModelDatabase db = ModelDatabase::open(path, OpenMode::CreateIfMissing);
            for (const TaughtClass& tc : sampleCell().classes) {
                PartClassRecord rec;
                rec.name = tc.name;
                rec.model_json = tc.model.toJson();
                rec.grips = tc.grips;
                db.saveClass(rec);
            }
        }
        std::vector<ClassSpec> specs;
        for (const PartClassRecord& rec : ModelDatabase::open(path, OpenMode::ReadOnly).loadAll())
            specs.push_back({rec.name, ShapeModel::fromJson(rec.model_json), rec.grips});
        QCOMPARE(specs.size(), sampleCell().classes.size());
        const SampleCell cell = SampleCell::fromClasses(specs, "test database");
        for (const TaughtClass& tc : cell.classes) {
            const TaughtClass& built = sampleCell().taught(tc.name);
            QCOMPARE(tc.grips.size(), built.grips.size());
            // The truth recovered by locating the part agrees with the taught pose, up to the
            // part's symmetry (a LIG strip located turned by 180 degrees is the same strip).
            const int order = std::max(1, tc.model.symmetryOrder());
            const Eigen::Vector2d c = tc.shape->centroid();
            for (size_t g = 0; g < tc.grips.size(); ++g) {
                double best = 1e9;
                for (int k = 0; k < order; ++k) {
                    const Location sym = Location::trans(c.x(), c.y(), 0) *
                                         Location::rz(360.0 * k / order) *
                                         Location::trans(-c.x(), -c.y(), 0);
                    best = std::min(best, ((sym * built.X_part_tool[g]).translation() -
                                           tc.X_part_tool[g].translation())
                                              .head<2>()
                                              .norm());
                }
                QVERIFY2(best < 0.2, qPrintable(QString("%1 grip %2: %3 mm")
                                                    .arg(QString::fromStdString(tc.name))
                                                    .arg(g + 1)
                                                    .arg(best)));
            }
        }
        PickingCellConfig cfg;
        cfg.parts = 10;
        cfg.seed = 5;
        const RunReport r = PickingCell(cell, cfg).run();
        QCOMPARE(tally(r), 10);
        QVERIFY(r.picked >= 7);
        QVERIFY_EXCEPTION_THROWN(SampleCell::fromClasses({}, "none"), std::invalid_argument);
    }

    void badSettings_areRejected() {
        PickingCellConfig cfg;
        cfg.parts = 0;
        QVERIFY_EXCEPTION_THROWN(PickingCell(sampleCell(), cfg), std::invalid_argument);
        cfg.parts = 10;
        cfg.calib_error_mm = -1;
        QVERIFY_EXCEPTION_THROWN(PickingCell(sampleCell(), cfg), std::invalid_argument);
    }
};

QTEST_GUILESS_MAIN(CellRunTest)
#include "CellRunTest.moc"

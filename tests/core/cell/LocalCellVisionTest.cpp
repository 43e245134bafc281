// The conveyor cell's vision seam (cell/CellVision): LocalCellVision, the run's own vision,
// decides each instance's grip exactly as the vision server does for `run --server` (PickPlanner
// over the whole frame with the same belt reference and reach left to the caller: the one
// decision of grasp/GripChoice), and PickingCell gets every image's instances through the
// interface it is given, whichever implementation that is.
#include <QtTest>

#include "camera/SceneRenderer.h"
#include "cell/LocalCellVision.h"
#include "cell/PickingCell.h"
#include "cell/SampleCell.h"
#include "grasp/SymmetricTurns.h"
#include "picking/PickPlanner.h"
#include "scene/PartLibrary.h"

using namespace visguide;

namespace {
const SampleCell& sampleCell() {
    static const SampleCell cell = SampleCell::build({"LIG", "COIN"});
    return cell;
}

// The empty belt as the cell images it at the start of a run (its own noise seed).
cv::Mat emptyBelt(const SampleCell& cell) {
    RenderSettings rs = cell.render;
    rs.seed = cell.render.seed + 7777777u;
    return SceneRenderer(cell.camera, rs).render(Scene{});
}

// Two LIG strips side by side 0.2 mm apart (a grip across either has a finger on the other), a
// LIG and a COIN alone.
Scene touchingAndAlone(const SampleCell& cell) {
    const std::shared_ptr<const PartShape> lig = samplePart("LIG");
    const std::shared_ptr<const PartShape> coin = samplePart("COIN");
    Scene scene;
    scene.table_z = cell.table_z;
    const Eigen::Vector2d c = lig->centroid();
    for (int row = 0; row <= 1; ++row)
        scene.addPart(lig, {420 - c.x(), -40 + row * (12.7 + 0.2) - c.y(), 0});
    scene.addPart(lig, {470 - c.x(), 60 - c.y(), 30});
    const Eigen::Vector2d cc = coin->centroid();
    scene.addPart(coin, {500 - cc.x(), -20 - cc.y(), 10});
    return scene;
}

std::vector<PartClassRecord> records(const SampleCell& cell) {
    std::vector<PartClassRecord> out;
    for (const TaughtClass& tc : cell.classes) {
        PartClassRecord r;
        r.name = tc.name;
        r.model_json = tc.model.toJson();
        r.grips = tc.grips;
        out.push_back(r);
    }
    return out;
}

// Counts what the cell asks of the vision it is given, passing it on to the run's own.
class CountingVision : public CellVision {
  public:
    void start(const CellVisionSetup& setup) override {
        ++starts;
        inner.start(setup);
    }
    std::vector<Instance> locate(const cv::Mat& image) override {
        ++locates;
        std::vector<Instance> found = inner.locate(image);
        last = found.size();
        return found;
    }
    CellGripDecision decide(std::size_t i) override {
        ++decisions;
        if (i >= last) ++out_of_range;
        return inner.decide(i);
    }
    LocalCellVision inner;
    int starts = 0, locates = 0, decisions = 0, out_of_range = 0;
    std::size_t last = 0;
};
}  // namespace

class LocalCellVisionTest : public QObject {
    Q_OBJECT
  private slots:
    void decide_isTheServersDecision_onTouchingAndFreeParts() {
        const SampleCell& cell = sampleCell();
        const cv::Mat belt = emptyBelt(cell);
        RenderSettings rs = cell.render;
        rs.seed = cell.render.seed + 5;
        const cv::Mat frame = SceneRenderer(cell.camera, rs).render(touchingAndAlone(cell));

        LocalCellVision local;
        CellVisionSetup setup;
        setup.calib = &cell.calib;
        for (const TaughtClass& tc : cell.classes) setup.classes.push_back(&tc);
        setup.empty_belt = belt;
        local.start(setup);
        const std::vector<Instance> found = local.locate(frame);

        PickSettings settings;
        settings.X_flange_tool = cell.X_flange_tool;
        PickPlanner planner(cell.calib, records(cell), settings);
        planner.setBeltReference(belt);
        const PickPlan plan = planner.plan(frame, cv::Mat(), ReachCheck::ByCaller);

        QCOMPARE(found.size(), size_t(4));
        QCOMPARE(plan.instances.size(), found.size());
        int chosen = 0, none = 0;
        for (std::size_t i = 0; i < found.size(); ++i) {
            const InstancePlan& ip = plan.instances[i];
            QCOMPARE(ip.instance.model, found[i].model);
            QCOMPARE(ip.instance.u, found[i].u);
            const CellGripDecision d = local.decide(i);
            const int server_grip = ip.chosen < 0 ? -1 : ip.grips[ip.chosen].number - 1;
            QCOMPARE(d.grip, server_grip);
            if (d.grip >= 0) {
                // The reply gives the turn's index; the client reads its angle off the class.
                const std::vector<double> turns =
                    symmetricTurnsDeg(cell.taught(ip.instance.model).model.symmetryOrder());
                QCOMPARE(d.turn_deg, turns.at(static_cast<size_t>(ip.grips[ip.chosen].turn)));
            }
            QCOMPARE(d.belt_doubtful, plan.segmentation.belt_doubtful);
            (d.grip >= 0 ? chosen : none)++;
        }
        // Both kinds of decision are compared: the strips side by side have no clear grip.
        QVERIFY2(chosen >= 2, qPrintable(QString::number(chosen)));
        QVERIFY2(none >= 1, qPrintable(QString::number(none)));
    }

    void run_getsEveryImageThroughTheVisionItIsGiven() {
        PickingCellConfig cfg;
        cfg.parts = 12;
        cfg.seed = 4;
        cfg.touching_share = 0.4;
        PickingCell cell(sampleCell(), cfg);
        const RunReport own = cell.run();
        CountingVision counting;
        const RunReport given = cell.run(counting);
        QCOMPARE(counting.starts, 1);
        QCOMPARE(counting.locates, given.images_processed);
        QVERIFY(counting.decisions >= given.parts_seen);
        QCOMPARE(counting.out_of_range, 0);
        QCOMPARE(given.picked, own.picked);
        QCOMPARE(given.skipped_no_clear_grip, own.skipped_no_clear_grip);
        QCOMPARE(given.missed, own.missed);
        QCOMPARE(given.collisions, own.collisions);
        QCOMPARE(given.grasp_error_mean_mm, own.grasp_error_mean_mm);
        QVERIFY(given.picked > 0);
    }
};

QTEST_GUILESS_MAIN(LocalCellVisionTest)
#include "LocalCellVisionTest.moc"

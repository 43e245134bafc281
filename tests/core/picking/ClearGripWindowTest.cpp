// The clear-grip test on windows of a frame (ClearGripWindow): the belt model comes from the
// whole frame, and a window cut by the image border around touching parts -- mostly part -- is
// never trusted on its own (issue 6: `visguide run --parts 5000 --seed 7 --touching 0.25` had
// one collision, part 4505, from such a window segmented alone).
#include <QtTest>

#include "camera/SceneRenderer.h"
#include "cell/SampleCell.h"
#include "grasp/GripChoice.h"
#include "picking/ClearGripWindow.h"
#include "scene/PartLibrary.h"
#include "vision/ObjectFinder.h"
#include "vision/Segmenter.h"

using namespace visguide;

namespace {
const SampleCell& sampleCell() {
    static const SampleCell cell = SampleCell::build({"LIG"});
    return cell;
}

// The empty belt as the cell images it at the start of a run (its own noise seed).
cv::Mat emptyBelt(const SampleCell& cell) {
    RenderSettings rs = cell.render;
    rs.seed = cell.render.seed + 7777777u;
    return SceneRenderer(cell.camera, rs).render(Scene{});
}

// LIG strips lying along base x, stacked across the belt (base y) 0.2 mm apart, three to a row
// end to end 0.5 mm apart; the pack's edge row runs off the view at base y = `edge_y`. The target
// strip (id 1) is the middle one of the row whose centre lies `inset_mm` inside that edge.
Scene packAtViewEdge(const SampleCell& cell, double edge_y, double inset_mm) {
    const std::shared_ptr<const PartShape> lig = samplePart("LIG");
    const Eigen::Vector2d c = lig->centroid();
    const double sign = edge_y > 0 ? 1.0 : -1.0;
    const double target_y = edge_y - sign * inset_mm;
    Scene scene;
    scene.table_z = cell.table_z;
    auto add = [&](double x, double y) { scene.addPart(lig, {x - c.x(), y - c.y(), 0}); };
    add(450, target_y);  // the target: id 1
    for (int row = -3; row <= 1; ++row)
        for (int col = -1; col <= 1; ++col) {
            if (row == 0 && col == 0) continue;
            add(450 + col * 64.0, target_y + sign * row * (12.7 + 0.2));
        }
    return scene;
}

// The grip the run chooses for the instance on the window's mask (grasp/GripChoice), or -1.
int firstClear(const ClearGripWindow& clear_grip, const SampleCell& cell, const cv::Mat& frame,
               const BeltModel& belt, const TaughtClass& tc, double reach, const Instance& inst) {
    const std::optional<ClearGripImage> window = clear_grip.prepare(frame, belt, reach, inst);
    if (!window) return -1;
    const Eigen::Vector2d uv(inst.u, inst.v);
    return chooseGrip(*window, cell.calib, tc.grips, tc.model.symmetryOrder(),
                      cell.calib.pixelToVis(uv), cell.calib.pixelAngleToVisDeg(uv, inst.angle_deg),
                      inst.scale, belt.belt_doubtful, belt.belt_doubt)
        .chosen;
}

// Where vision puts the target strip, located alone at its pose in the pack.
Instance locateAlone(const SampleCell& cell, const Scene& pack) {
    Scene alone;
    alone.table_z = pack.table_z;
    alone.parts.push_back(pack.parts.front());
    ObjectFinder finder;
    finder.addModel(cell.taught("LIG").model);
    const FindResult found = finder.find(SceneRenderer(cell.camera, cell.render).render(alone));
    if (found.instances.size() != 1)
        qFatal("the target strip alone: %d instances", int(found.instances.size()));
    return found.instances.front();
}
}  // namespace

class ClearGripWindowTest : public QObject {
    Q_OBJECT
  private slots:
    // Regression (issue 6, part 4505): with the belt model of the frame the fingers are seen on
    // the neighbouring strips and no grip is clear; the same window segmented on its own is
    // mostly part, and the segmenter now says so instead of handing back a belt-coloured mask.
    void borderClippedWindow_mostlyTouchingParts_isNotClear_regression_issue6() {
        const SampleCell& cell = sampleCell();
        const TaughtClass& lig = cell.taught("LIG");
        const double view_half_y = cell.camera.height * cell.camera.mmPerPixelAt(cell.table_z) / 2;
        for (double edge : {view_half_y, -view_half_y}) {
            const Scene pack = packAtViewEdge(cell, edge, 15.0);
            const Instance inst = locateAlone(cell, pack);
            const cv::Mat frame = SceneRenderer(cell.camera, cell.render).render(pack);

            Segmenter segmenter;
            segmenter.setReference(emptyBelt(cell));
            const ClearGripWindow clear_grip(segmenter, cell.calib);
            const double reach = ClearGripWindow::reachMm(lig.grips);
            const cv::Rect roi = clear_grip.window(inst, reach, frame.size());
            // The staged case: the window is cut by the image border and mostly part.
            QVERIFY2(roi.height < roi.width * 0.9, "the window is not clipped by the border");
            const Segmentation whole = segmenter.segment(frame);
            QVERIFY(!whole.belt_doubtful);
            const double part_share = cv::countNonZero(whole.mask(roi)) / double(roi.area());
            QVERIFY2(part_share > 0.6, qPrintable(QString("part share %1").arg(part_share)));

            const BeltModel belt = segmenter.fitBelt(frame);
            QCOMPARE(firstClear(clear_grip, cell, frame, belt, lig, reach, inst), -1);

            // The old way: the window segmented alone against its crop of the reference.
            Segmenter alone;
            alone.setReference(emptyBelt(cell)(roi).clone());
            const Segmentation window_alone = alone.segment(frame(roi).clone());
            QVERIFY2(window_alone.belt_doubtful, "a mostly-part window must be flagged");
            QVERIFY(!window_alone.belt_doubt.empty());
            // ... and its mask, had it been trusted, misses the parts: the belt level locked onto
            // them (what the flag and the frame-wide belt model guard against).
            cv::Mat both;
            cv::bitwise_and(window_alone.mask, whole.mask(roi), both);
            const double parts_kept =
                cv::countNonZero(both) / double(cv::countNonZero(whole.mask(roi)));
            QVERIFY2(parts_kept < 0.2, qPrintable(QString("parts kept %1").arg(parts_kept)));
        }
    }

    // The same strip with room around it: its grips are clear (the test above is not blocking
    // everything near the border).
    void borderClippedWindow_strayFree_isClear() {
        const SampleCell& cell = sampleCell();
        const TaughtClass& lig = cell.taught("LIG");
        const double view_half_y = cell.camera.height * cell.camera.mmPerPixelAt(cell.table_z) / 2;
        Scene pack = packAtViewEdge(cell, view_half_y, 15.0);
        pack.parts.resize(1);
        const Instance inst = locateAlone(cell, pack);
        const cv::Mat frame = SceneRenderer(cell.camera, cell.render).render(pack);
        Segmenter segmenter;
        segmenter.setReference(emptyBelt(cell));
        const ClearGripWindow clear_grip(segmenter, cell.calib);
        const double reach = ClearGripWindow::reachMm(lig.grips);
        const cv::Rect roi = clear_grip.window(inst, reach, frame.size());
        QVERIFY2(roi.height < roi.width * 0.9, "the window is not clipped by the border");
        QVERIFY(firstClear(clear_grip, cell, frame, segmenter.fitBelt(frame), lig, reach, inst) >=
                0);
    }

    void doubtfulBeltModel_noGripIsClear() {
        const SampleCell& cell = sampleCell();
        const TaughtClass& lig = cell.taught("LIG");
        Scene pack = packAtViewEdge(cell, 128, 60.0);
        pack.parts.resize(1);
        const Instance inst = locateAlone(cell, pack);
        const cv::Mat frame = SceneRenderer(cell.camera, cell.render).render(pack);
        Segmenter segmenter;
        segmenter.setReference(emptyBelt(cell));
        const ClearGripWindow clear_grip(segmenter, cell.calib);
        const double reach = ClearGripWindow::reachMm(lig.grips);
        BeltModel belt = segmenter.fitBelt(frame);
        QVERIFY(firstClear(clear_grip, cell, frame, belt, lig, reach, inst) >= 0);
        belt.belt_doubtful = true;
        QCOMPARE(firstClear(clear_grip, cell, frame, belt, lig, reach, inst), -1);
    }
};

QTEST_GUILESS_MAIN(ClearGripWindowTest)
#include "ClearGripWindowTest.moc"

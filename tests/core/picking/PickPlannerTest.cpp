// PickPlanner's decision for one image: a mask the segmenter doubts is no evidence of free belt,
// so no grip is clear on it (the guard the conveyor's run has had since its one collision), while
// every grip's location is still reported. The clear-grip test on each instance's window of the
// frame's mask decides as the test on the whole mask does. A part of another colour (lighter than
// the belt, or faint) blocks a finger.
#include <QtTest>

#include "camera/SceneRenderer.h"
#include "cell/SampleCell.h"
#include "grasp/ClearGripImage.h"
#include "picking/PickPlanner.h"
#include "scene/Scene.h"

using namespace visguide;

class PickPlannerTest : public QObject {
    Q_OBJECT

    static PartClassRecord record(const TaughtClass& c) {
        PartClassRecord r;
        r.name = c.name;
        r.model_json = c.model.toJson();
        r.grips = c.grips;
        return r;
    }

  private slots:
    void doubtfulBelt_noGripIsClear() {
        const SampleCell cell = SampleCell::build({"LIG"});
        Scene scene;
        scene.table_z = cell.table_z;
        const auto shape = cell.taught("LIG").shape;
        const Eigen::Vector2d c = shape->centroid();
        scene.addPart(shape, PlanarPose{450 - c.x(), -c.y(), 35});
        const cv::Mat image = SceneRenderer(cell.camera, cell.render).render(scene);

        PickSettings settings;
        settings.X_flange_tool = cell.X_flange_tool;
        const PickPlanner trusting(cell.calib, {record(cell.taught("LIG"))}, settings);
        const PickPlan ok = trusting.plan(image);
        QCOMPARE(ok.instances.size(), size_t(1));
        QVERIFY(!ok.segmentation.belt_doubtful);
        QVERIFY2(ok.instances[0].chosen >= 0, ok.instances[0].why_none.c_str());

        // The belt expected of the other polarity: the segmenter doubts what it fitted.
        settings.finder.segmentation.expected_polarity = -ok.segmentation.polarity;
        const PickPlanner doubting(cell.calib, {record(cell.taught("LIG"))}, settings);
        const PickPlan doubt = doubting.plan(image);
        QVERIFY(doubt.segmentation.belt_doubtful);
        QCOMPARE(doubt.instances.size(), size_t(1));
        const InstancePlan& ip = doubt.instances[0];
        QCOMPARE(ip.chosen, -1);
        QVERIFY2(ip.why_none.find("doubtful") != std::string::npos, ip.why_none.c_str());
        QCOMPARE(ip.grips.size(), ok.instances[0].grips.size());
        for (size_t g = 0; g < ip.grips.size(); ++g) {
            QVERIFY(!ip.grips[g].clear);
            // The locations are the same; only the decision changed.
            QVERIFY((ip.grips[g].X_base_tool.translation() -
                     ok.instances[0].grips[g].X_base_tool.translation())
                        .norm() < 1e-9);
        }
    }

    // A part of another colour beside a dark one on a grey belt -- lighter than the belt, or
    // darker but faint (a quarter of the contrast): its pixels are part to the clear-grip test, so
    // a grip whose finger would land on it is not clear. Segmented as before it was belt (one
    // polarity, one threshold), and the same grip was clear.
    void partOfAnotherColour_blocksAFinger_data() {
        QTest::addColumn<double>("grey");
        QTest::newRow("lighter than the belt") << 175.0;
        QTest::newRow("darker, faint") << 108.0;
    }
    void partOfAnotherColour_blocksAFinger() {
        QFETCH(double, grey);
        const SampleCell cell = SampleCell::build({"LIG", "COIN"});
        PickSettings settings;
        settings.X_flange_tool = cell.X_flange_tool;
        const std::vector<PartClassRecord> records = {record(cell.taught("LIG"))};
        const PickPlanner planner(cell.calib, records, settings);
        settings.finder.both_polarities = false;
        const PickPlanner asBefore(cell.calib, records, settings);
        const auto lig = cell.taught("LIG").shape, coin = cell.taught("COIN").shape;
        int blocked = 0, over = 0, missed = 0, missed_before = 0;
        for (int k = 0; k < 24; ++k) {  // the light COIN around the LIG, 30 degrees apart
            Scene scene;
            scene.table_z = cell.table_z;
            const Eigen::Vector2d cl = lig->centroid(), cc = coin->centroid();
            const int dark = scene.addPart(lig, PlanarPose{450 - cl.x(), -cl.y(), 35});
            const double a = k * CV_PI / 6, r = k < 12 ? 30 : 24;
            const int light = scene.addPart(
                coin, PlanarPose{450 + r * std::cos(a) - cc.x(), r * std::sin(a) - cc.y(), 0});
            RenderSettings rs = cell.render;
            rs.belt_grey = 128;
            rs.part_grey_by_id = {{dark, 45}, {light, grey}};  // the fewer outliers
            const cv::Mat image = SceneRenderer(cell.camera, rs).render(scene);
            const PickPlan both = planner.plan(image), one = asBefore.plan(image);
            QCOMPARE(both.segmentation.two_sided, grey > 128);
            QVERIFY(both.segmentation.faintest_contrast < both.segmentation.part_contrast);
            QVERIFY(!one.segmentation.two_sided);
            QVERIFY(both.instances.size() <= 1);  // the COIN is no class here
            QVERIFY(one.instances.size() <= 1);
            // Laid over the LIG's end (k = 0), the COIN can hide it: a miss, no unsafe grip.
            if (both.instances.empty()) {
                ++missed;
                continue;
            }
            const auto& gb = both.instances[0].grips;
            for (const GripPlan& g : gb) {
                int onOther = 0;
                for (const FingerClearance& f : g.clearance.fingers) onOther += f.foreground_pixels;
                if (onOther == 0) continue;
                ++over;
                QVERIFY(!g.clear);
            }
            if (one.instances.empty()) {  // segmented as before, the LIG itself was lost
                ++missed_before;
                continue;
            }
            const auto& go = one.instances[0].grips;
            QCOMPARE(gb.size(), go.size());
            // The other part was belt, or its edge too faint, as segmented before: the grip was
            // clear there.
            for (size_t g = 0; g < gb.size(); ++g) blocked += go[g].clear && !gb[g].clear ? 1 : 0;
        }
        qInfo(
            "%d grips with a finger over the other part; %d clear as segmented before and "
            "refused now; the LIG missed %d times (as segmented before: %d)",
            over, blocked, missed, missed_before);
        QVERIFY(blocked > 0);
        QVERIFY2(missed <= 1, qPrintable(QString("the LIG missed %1 times").arg(missed)));
    }

    // Parts of three sample classes lying touching and close: each instance's window (cut from the
    // frame's mask) gives every finger the counts, visibility and clear decision of the whole
    // mask, and the clearance too wherever a part lies within the window's reach.
    void windows_decideAsTheWholeMask() {
        // (SampleCell::build's own LA grip is not clear on its teaching image: not taught here.)
        const SampleCell cell = SampleCell::build({"COIN", "TE", "LIG"});
        Scene scene;
        scene.table_z = cell.table_z;
        const double at[][3] = {{400, -30, 10}, {432, -28, 200}, {470, 20, 95},  {505, 25, -60},
                                {440, 40, 33},  {380, 30, 150},  {520, -40, 270}};
        const char* names[] = {"COIN", "TE", "LIG", "COIN", "TE", "LIG", "TE"};
        for (int i = 0; i < 7; ++i) {
            const auto shape = cell.taught(names[i]).shape;
            const Eigen::Vector2d c = shape->centroid();
            scene.addPart(shape, PlanarPose{at[i][0] - c.x(), at[i][1] - c.y(), at[i][2]});
        }
        const cv::Mat image = SceneRenderer(cell.camera, cell.render).render(scene);
        PickSettings settings;
        settings.X_flange_tool = cell.X_flange_tool;
        std::vector<PartClassRecord> records;
        for (const char* n : {"COIN", "TE", "LIG"}) records.push_back(record(cell.taught(n)));
        const PickPlanner planner(cell.calib, records, settings);
        const PickPlan plan = planner.plan(image);
        QVERIFY(plan.instances.size() >= 5);
        const ClearGripImage whole(plan.segmentation.mask, cv::Mat(), cell.calib.mmPerPixel(),
                                   plan.segmentation.edge_share, plan.segmentation.normalized,
                                   settings.tolerance);
        int fingers = 0, covered = 0;
        for (const InstancePlan& ip : plan.instances) {
            const InstancePlan ref = planner.planInstance(ip.instance, whole);
            QCOMPARE(ip.chosen, ref.chosen);
            QCOMPARE(ip.grips.size(), ref.grips.size());
            for (size_t g = 0; g < ip.grips.size(); ++g) {
                QCOMPARE(ip.grips[g].clear, ref.grips[g].clear);
                const auto& a = ip.grips[g].clearance.fingers;
                const auto& b = ref.grips[g].clearance.fingers;
                QCOMPARE(a.size(), b.size());
                for (size_t f = 0; f < a.size(); ++f) {
                    ++fingers;
                    covered += a[f].foreground_pixels > 0 ? 1 : 0;
                    QCOMPARE(a[f].pixels, b[f].pixels);
                    QCOMPARE(a[f].foreground_pixels, b[f].foreground_pixels);
                    QCOMPARE(a[f].visible, b[f].visible);
                    if (b[f].clearance_mm < 5)  // well inside every window's 5 mm beyond reach
                        QVERIFY(std::abs(a[f].clearance_mm - b[f].clearance_mm) < 1e-9);
                }
            }
        }
        qInfo("%zu instances, %d fingers compared, %d over a part", plan.instances.size(), fingers,
              covered);
        QVERIFY(covered > 0);  // the scene tests both outcomes
    }
};

QTEST_APPLESS_MAIN(PickPlannerTest)
#include "PickPlannerTest.moc"

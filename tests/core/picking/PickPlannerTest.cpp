// PickPlanner's decision for one image: a mask the segmenter doubts is no evidence of free belt,
// so no grip is clear on it (the guard the conveyor's run has had since its one collision), while
// every grip's location is still reported.
#include <QtTest>

#include "camera/SceneRenderer.h"
#include "cell/SampleCell.h"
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
};

QTEST_APPLESS_MAIN(PickPlannerTest)
#include "PickPlannerTest.moc"

// Grips on parts of another size than the trained one (issue 10): a grip is a point on the part,
// so on an instance measured at scale s its offset from the model frame scales by s, while the
// fingers, the opening and z_off stay the gripper's. The sample cell's TE is taught at its own
// size; tees 4% and 10% smaller and larger are rendered at new poses, and the pick the planner
// computes must land on the taught point of the scaled part.
#include <QtTest>
#include <cmath>

#include "camera/SceneRenderer.h"
#include "cell/SampleCell.h"
#include "grasp/GraspFrames.h"
#include "grasp/GraspTeaching.h"
#include "picking/PickPlanner.h"
#include "scene/Scene.h"

using namespace visguide;

namespace {

std::shared_ptr<const PartShape> scaled(const PartShape& shape, double k) {
    auto out = std::make_shared<PartShape>(shape);
    for (auto& p : out->outline) p *= k;
    for (auto& hole : out->holes)
        for (auto& p : hole) p *= k;
    return out;
}

}  // namespace

class ScaledGraspTest : public QObject {
    Q_OBJECT

  private slots:
    void offsetsScaleWithTheInstance() {
        GraspStyle gs;
        gs.x_off = 20;
        gs.y_off = -5;
        gs.rz_off = 30;
        gs.teach_model_angle_deg = 10;
        const Eigen::Vector2d C(100, 50);
        const Location at1 = instanceObjectFrame(gs, C, 55);
        const Location at2 = instanceObjectFrame(gs, C, 55, 1.05);
        const Eigen::Vector2d d1 = at1.translation().head<2>() - C;
        const Eigen::Vector2d d2 = at2.translation().head<2>() - C;
        QVERIFY((d2 - 1.05 * d1).norm() < 1e-9);
        QCOMPARE(at2.headingDeg(), at1.headingDeg());  // the heading does not scale
        QVERIFY_EXCEPTION_THROWN(instanceObjectFrame(gs, C, 55, 0), std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(instanceObjectFrame(gs, C, 55, std::nan("")),
                                 std::invalid_argument);
    }

    void teachingAtAScaleStoresTheOffsetsAtTheTrainedSize() {
        const Location X_base_vis = Location::trans(400, -20, 0, 0, 0, 15);
        const Location pt_rob = X_base_vis * Location::trans(130, 40, 6, 0, 180, 25);
        const Eigen::Vector2d p_vis_C(110, 30);
        const GraspTeaching at1 = teachGraspStyle(X_base_vis, pt_rob, p_vis_C, 0, 1.0);
        const GraspTeaching at2 = teachGraspStyle(X_base_vis, pt_rob, p_vis_C, 0, 1.04);
        QVERIFY(std::abs(at2.gs.x_off * 1.04 - at1.gs.x_off) < 1e-9);
        QVERIFY(std::abs(at2.gs.y_off * 1.04 - at1.gs.y_off) < 1e-9);
        QCOMPARE(at2.gs.z_off, at1.gs.z_off);
        QCOMPARE(at2.gs.rz_off, at1.gs.rz_off);
        // On the teaching part itself (measured at 1.04) the pick is HERE again.
        const Location X_vis_obj = instanceObjectFrame(at2.gs, p_vis_C, 0, 1.04);
        const Location again = graspToolInBase(X_base_vis, X_vis_obj, at2.gs);
        QVERIFY((again.translation() - pt_rob.translation()).norm() < 1e-9);
    }

    void picksLandOnTheTaughtPointOfAScaledPart_data() {
        QTest::addColumn<double>("size");
        QTest::addColumn<double>("theta");
        QTest::newRow("0.96 at 40 deg") << 0.96 << 40.0;
        QTest::newRow("1.04 at -70 deg") << 1.04 << -70.0;
        QTest::newRow("1.00 at 130 deg") << 1.00 << 130.0;
        QTest::newRow("0.90 at 10 deg") << 0.90 << 10.0;
        QTest::newRow("1.10 at -150 deg") << 1.10 << -150.0;
    }

    void picksLandOnTheTaughtPointOfAScaledPart() {
        QFETCH(double, size);
        QFETCH(double, theta);
        const SampleCell cell = SampleCell::build({"TE"});
        const TaughtClass& te = cell.taught("TE");
        PartClassRecord record;
        record.name = te.name;
        record.model_json = te.model.toJson();
        record.grips = te.grips;
        PickSettings settings;
        settings.X_flange_tool = cell.X_flange_tool;
        const PickPlanner planner(cell.calib, {record}, settings);

        Scene scene;
        scene.table_z = cell.table_z;
        const auto shape = scaled(*te.shape, size);
        const Eigen::Vector2d c = shape->centroid();
        const PlanarPose pose{440 - c.x(), -15 - c.y(), theta};
        scene.addPart(shape, pose);
        const cv::Mat image = SceneRenderer(cell.camera, cell.render).render(scene);
        const PickPlan plan = planner.plan(image);
        QCOMPARE(plan.instances.size(), size_t(1));
        const InstancePlan& ip = plan.instances.front();
        // The targets: scale within 0.2%, grasps within 0.05 mm.
        QVERIFY2(
            std::abs(ip.instance.scale / size - 1) < 0.002,
            qPrintable(QString("measured scale %1, rendered %2").arg(ip.instance.scale).arg(size)));

        const Location X_base_part = Location::trans(pose.x, pose.y, cell.table_z, pose.theta_deg);
        QCOMPARE(ip.grips.size(), te.X_part_tool.size());
        for (size_t g = 0; g < ip.grips.size(); ++g) {
            // The taught tool point on the part, the part scaled about its own frame.
            const Eigen::Vector3d p_part_tool = te.X_part_tool[g].translation();
            const Eigen::Vector3d p_base_true =
                X_base_part *
                Eigen::Vector3d(size * p_part_tool.x(), size * p_part_tool.y(), p_part_tool.z());
            const Eigen::Vector3d p_base_pick = ip.grips[g].X_base_tool.translation();
            const double err = (p_base_pick.head<2>() - p_base_true.head<2>()).norm();
            qInfo("size %.2f grip %zu: pick %.4f mm from the taught point", size, g + 1, err);
            QVERIFY2(err < 0.05,
                     qPrintable(
                         QString("grip %1: pick %2 mm from the taught point").arg(g + 1).arg(err)));
            QVERIFY(std::abs(p_base_pick.z() - p_base_true.z()) < 0.05);  // z does not scale
            // Placed as on the trained size, the same grip would miss by 4-10% of the offset.
            if (std::abs(size - 1) > 0.01) {
                const Eigen::Vector2d uv(ip.instance.u, ip.instance.v);
                const Location unscaled = graspToolInBase(
                    cell.calib.X_base_vis(),
                    instanceObjectFrame(
                        te.grips[g].gs, cell.calib.pixelToVis(uv),
                        cell.calib.pixelAngleToVisDeg(uv, ip.instance.angle_deg) +
                            360.0 * ip.grips[g].turn / std::max(1, ip.instance.symmetry_order)),
                    te.grips[g].gs);
                const double unscaled_err =
                    (unscaled.translation().head<2>() - p_base_true.head<2>()).norm();
                QVERIFY2(unscaled_err > 0.5,
                         qPrintable(QString("grip %1: unscaled error only %2 mm")
                                        .arg(g + 1)
                                        .arg(unscaled_err)));
            }
        }
    }
};

QTEST_APPLESS_MAIN(ScaledGraspTest)
#include "ScaledGraspTest.moc"

// Teaching one grip from an image (picking/GripTeacher, paper section 4 steps 8-13): the part
// under the tool, the model's instance on it, Gs_m, and the grip's clear-grip test; the one
// rule teach-grasp, the sample cell and the Studio teach by.
#include <QtTest>

#include "camera/SceneRenderer.h"
#include "cell/SampleCell.h"
#include "grasp/GraspFrames.h"
#include "picking/GripTeacher.h"
#include "scene/PartLibrary.h"

using namespace visguide;

namespace {
const SampleCell& cell() {
    static const SampleCell c = SampleCell::build({"LIG"});
    return c;
}
// The sample cell's gripper (samples/cell/cell.json), as the operator teaches with it.
Grip gripper() {
    const GripperDescription& hand = cell().description.gripper;
    Grip g;
    g.opening_mm = hand.opening_mm;
    g.fingers.assign(std::size_t(hand.fingers),
                     FingerShape{hand.finger_width_mm, hand.finger_height_mm});
    g.safety_margin_mm = hand.safety_margin_mm;
    return g;
}
// A LIG at `pose` with a second one beside it, and the image the camera takes.
cv::Mat twoStrips(const PlanarPose& pose, Scene& scene) {
    const auto lig = samplePart("LIG");
    scene.table_z = cell().table_z;
    scene.addPart(lig, pose);
    scene.addPart(lig, {pose.x + 20, pose.y + 60, pose.theta_deg + 90});
    return SceneRenderer(cell().camera, cell().render).render(scene);
}
// How far from pt.rob the taught grip puts the tool when the part is located where it was taught
// (run time's vis.loc : Gs_m on the taught instance), mm.
double toolGapMm(const TaughtGrip& t, const Location& pt_rob) {
    const Eigen::Vector2d uv(t.instance.u, t.instance.v);
    const Location X_vis_obj = instanceObjectFrame(
        t.grip.gs, cell().calib.pixelToVis(uv),
        cell().calib.pixelAngleToVisDeg(uv, t.instance.angle_deg), t.instance.scale);
    const Location X_base_tool = graspToolInBase(cell().calib.X_base_vis(), X_vis_obj, t.grip.gs);
    return (X_base_tool.translation() - pt_rob.translation()).norm();
}
}  // namespace

class GripTeacherTest : public QObject {
    Q_OBJECT
  private slots:
    // Taught at a new pose beside another part, the grip puts the tool back on pt.rob when the
    // same part is located there: the round trip of teaching and run time.
    void taughtGrip_reproducesHere() {
        const TaughtClass& lig = cell().taught("LIG");
        const PlanarPose pose{400, 30, 35};
        Scene scene;
        const cv::Mat image = twoStrips(pose, scene);
        const Location X_base_part =
            Location::trans(pose.x, pose.y, cell().table_z, pose.theta_deg);
        const Location pt_rob = X_base_part * lig.X_part_tool.front();
        const TaughtGrip t =
            teachGrip(image, cv::Mat(), cell().calib, lig.model, pt_rob, gripper());
        QVERIFY2(t.clearance.clear, t.clearance.reason.c_str());
        QCOMPARE(t.grip.opening_mm, cell().description.gripper.opening_mm);
        QVERIFY(t.grip.pt_rob.isApprox(pt_rob));
        const double err = toolGapMm(t, pt_rob);
        // vis.loc is taken at the blob's C, run time at the model's origin: they differ by ~0.01
        // px under even light, ~0.04 px (0.011 mm) under the sample cell's gradient and blur.
        QVERIFY2(err < 0.02, qPrintable(QString::number(err)));
    }

    // A disc with an off-centre hole: its outline is a circle, so its instances are reported at
    // the circle's centre, not at C (ShapeModel::reportedOrigin). Gs_m is taught relative to the
    // same point, so the grip still puts the tool back on pt.rob.
    void nearRoundPart_taughtGripReproducesHere() {
        auto disc = std::make_shared<PartShape>();
        disc->name = "DISC";
        for (int k = 0; k < 72; ++k)
            disc->outline.push_back({15 * std::cos(k * CV_PI / 36), 15 * std::sin(k * CV_PI / 36)});
        Polygon2d hole;
        for (int k = 0; k < 24; ++k)
            hole.push_back({7 + 3 * std::cos(-k * CV_PI / 12), 3 * std::sin(-k * CV_PI / 12)});
        disc->holes.push_back(hole);
        auto render = [&](const PlanarPose& pose) {
            Scene scene;
            scene.table_z = cell().table_z;
            scene.addPart(disc, pose);
            return SceneRenderer(cell().camera, cell().render).render(scene);
        };
        const ShapeModel model = ShapeModel::train("DISC", render({450, 0, 0}));
        QVERIFY(model.reportedOrigin() != cv::Point2d(0, 0));
        const PlanarPose pose{420, 25, 50};
        const Location X_base_part =
            Location::trans(pose.x, pose.y, cell().table_z, pose.theta_deg);
        const Location pt_rob = X_base_part * Location::trans(3, -9, 2, 0, 180, 20);
        const TaughtGrip t =
            teachGrip(render(pose), cv::Mat(), cell().calib, model, pt_rob, gripper());
        const double err = toolGapMm(t, pt_rob);
        QVERIFY2(err < 0.02, qPrintable(QString::number(err)));
    }

    void noPartUnderTheTool_isTheOperatorsError() {
        const TaughtClass& lig = cell().taught("LIG");
        Scene scene;
        const cv::Mat image = twoStrips({400, 30, 35}, scene);
        const Location pt_rob = Location::trans(520, -90, cell().table_z + 1, 0, 180, 0);
        QVERIFY_EXCEPTION_THROWN(
            teachGrip(image, cv::Mat(), cell().calib, lig.model, pt_rob, gripper()), TeachError);
    }

    void blobUnderTool_nearestWhoseBoxHoldsTheTool() {
        Blob a, b;
        a.bbox = cv::Rect(0, 0, 100, 100);
        a.uv_C = {50, 50};
        b.bbox = cv::Rect(40, 40, 100, 100);
        b.uv_C = {90, 90};
        QCOMPARE(blobUnderTool({a, b}, {60, 60})->uv_C.x, 50.0);
        QCOMPARE(blobUnderTool({a, b}, {85, 85})->uv_C.x, 90.0);
        QVERIFY(!blobUnderTool({a, b}, {150, 10}));
        Instance near, far;
        near.u = near.v = 52;
        far.u = far.v = 70;
        QCOMPARE(instanceOnBlob({far, near}, a, 40)->u, 52.0);
        QVERIFY(!instanceOnBlob({far}, a, 40));  // 28 px away: more than a quarter of 40
    }
};

QTEST_GUILESS_MAIN(GripTeacherTest)
#include "GripTeacherTest.moc"

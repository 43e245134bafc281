// The world as built apart from what the controller believes (issue 11): trueCamera and trueArm
// do what they state, and in a conveyor run each error reaches the grasp the way section 3 says
// it should -- EOL carries calibration and arm errors into the grasp, ECL cancels them -- with
// figures that could come out otherwise: nothing here is true by construction.
#include <QtTest>
#include <cmath>

#include "cell/PickingCell.h"
#include "cell/SampleCell.h"
#include "cell/WorldErrors.h"

using namespace visguide;

namespace {
const SampleCell& sampleCell() {
    static const SampleCell cell = SampleCell::build({"COIN", "TE", "LIG"});
    return cell;
}

RunReport runWith(ServoStructure servo, const CameraError& camera, const RobotError& robot) {
    PickingCellConfig cfg;
    cfg.parts = 24;
    cfg.seed = 3;
    cfg.servo = servo;
    cfg.camera_error = camera;
    cfg.robot_error = robot;
    return PickingCell(sampleCell(), cfg).run();
}

// The camera's height above the table, where the parts lie.
double cameraHeight() {
    return sampleCell().camera.X_base_cam.translation().z() - sampleCell().table_z;
}
}  // namespace

Q_DECLARE_METATYPE(visguide::CameraError)
Q_DECLARE_METATYPE(visguide::RobotError)

class WorldErrorsTest : public QObject {
    Q_OBJECT
  private slots:
    void trueCamera_movesTurnsAndZoomsAsStated() {
        const CameraModel& believed = sampleCell().camera;
        const Eigen::Vector3d below = believed.backProject(
            {believed.width / 2.0, believed.height / 2.0}, sampleCell().table_z);
        const double mm_per_px = believed.mmPerPixelAt(sampleCell().table_z);
        CameraError moved;
        moved.pose = {2, 0, 0, 0, 0, 0};
        // The camera 2 mm along x: the table point below it is imaged 2 mm the other way.
        const Eigen::Vector2d d =
            trueCamera(believed, moved).project(below) - believed.project(below);
        QVERIFY2(std::abs(d.norm() * mm_per_px - 2) < 0.01, qPrintable(QString::number(d.norm())));
        CameraError turned;
        turned.pose = {0, 0, 0, 1, 0, 0};
        const double shift_mm =
            (trueCamera(believed, turned).project(below) - believed.project(below)).norm() *
            mm_per_px;
        QVERIFY2(std::abs(shift_mm - cameraHeight() * std::tan(M_PI / 180)) < 0.02 * shift_mm,
                 qPrintable(QString::number(shift_mm)));
        CameraError zoomed;
        zoomed.focal_percent = 1;
        QCOMPARE(trueCamera(believed, zoomed).fx, believed.fx * 1.01);
        QVERIFY(!CameraError{}.any() && moved.any() && zoomed.any());
    }

    void trueArm_longerLinksAndJointZeros() {
        const ScaraModel& model = sampleCell().robot;
        const ScaraModel arm = trueArm(model, {1, -2, 0, 0});
        QCOMPARE(arm.a1_mm, model.a1_mm + 1);
        QCOMPARE(arm.a2_mm, model.a2_mm - 2);
        QCOMPARE(jointOffset({0, 0, 0.3, -0.2}), JointVector(0.3, -0.2, 0, 0));
        QVERIFY(!RobotError{}.any() && RobotError({0, 0, 0, 0.1}).any());
    }

    void run_errorsReachTheGraspAsSectionThreeSays_data() {
        QTest::addColumn<CameraError>("camera");
        QTest::addColumn<RobotError>("robot");
        QTest::addColumn<double>("eol_lo");  // the EOL grasp error's mean, mm
        QTest::addColumn<double>("eol_hi");
        QTest::addColumn<double>("ecl_lo");  // the ECL grasp error's mean, mm
        QTest::addColumn<double>("ecl_hi");
        const double tilt = cameraHeight() * std::tan(M_PI / 180);
        auto cam = [](std::array<double, 6> pose, double focal = 0) {
            CameraError e;
            e.pose = pose;
            e.focal_percent = focal;
            return e;
        };
        // Both structures as built: the grasp error of vision and servo alone.
        QTest::newRow("no error") << CameraError{} << RobotError{} << 0.0 << 0.1 << 0.0 << 0.3;
        // to.cam's translation is in EOL's grasp one for one; ECL sees part and tool alike.
        QTest::newRow("camera moved 2 mm")
            << cam({2, 0, 0, 0, 0, 0}) << RobotError{} << 1.8 << 2.2 << 0.0 << 0.3;
        // A 1-degree tilt moves the view by the height times tan(1 deg) (14 mm): ECL keeps only
        // the parallax between the part's face and the fingertips' height.
        QTest::newRow("camera tilted 1 deg")
            << cam({0, 0, 0, 1, 0, 0}) << RobotError{} << 0.9 * tilt << 1.1 * tilt << 0.0 << 0.5;
        // The arm's model errors: EOL carries them (1.5 mm; 0.3 deg at ~500 mm is 2.6 mm), ECL
        // measures the tool in the image.
        QTest::newRow("outer link 1.5 mm longer")
            << CameraError{} << RobotError{0, 1.5, 0, 0} << 1.3 << 1.7 << 0.0 << 0.3;
        QTest::newRow("J1 zero 0.3 deg off")
            << CameraError{} << RobotError{0, 0, 0.3, 0} << 2.0 << 3.3 << 0.0 << 0.3;
        // What ECL cannot cancel: a camera turned about its axis turns the belt's direction in
        // vis, so the tracker's prediction of where the part has gone drifts sideways; ECL
        // measures the tool against that prediction, not against the part.
        QTest::newRow("camera turned 1 deg about its axis")
            << cam({0, 0, 0, 0, 0, 1}) << RobotError{} << 0.6 << 2.0 << 0.6 << 2.0;
    }

    void run_errorsReachTheGraspAsSectionThreeSays() {
        QFETCH(CameraError, camera);
        QFETCH(RobotError, robot);
        QFETCH(double, eol_lo);
        QFETCH(double, eol_hi);
        QFETCH(double, ecl_lo);
        QFETCH(double, ecl_hi);
        const RunReport eol = runWith(ServoStructure::EndpointOpenLoop, camera, robot);
        const RunReport ecl = runWith(ServoStructure::EndpointClosedLoop, camera, robot);
        qInfo("EOL %.3f mm mean (%d picked), ECL %.3f mm mean (%d picked)", eol.grasp_error_mean_mm,
              eol.picked, ecl.grasp_error_mean_mm, ecl.picked);
        QVERIFY(eol.parts_seen > 0 && ecl.parts_seen > 0);
        QVERIFY2(eol.grasp_error_mean_mm >= eol_lo && eol.grasp_error_mean_mm <= eol_hi,
                 qPrintable(QString("EOL %1 mm").arg(eol.grasp_error_mean_mm)));
        QVERIFY2(ecl.grasp_error_mean_mm >= ecl_lo && ecl.grasp_error_mean_mm <= ecl_hi,
                 qPrintable(QString("ECL %1 mm").arg(ecl.grasp_error_mean_mm)));
    }

    void badErrors_areRejected() {
        PickingCellConfig cfg;
        cfg.parts = 5;
        cfg.camera_error.pose[3] = std::nan("");
        QVERIFY_EXCEPTION_THROWN(PickingCell(sampleCell(), cfg), std::invalid_argument);
        cfg.camera_error = {};
        cfg.camera_error.focal_percent = 80;
        QVERIFY_EXCEPTION_THROWN(PickingCell(sampleCell(), cfg), std::invalid_argument);
        cfg.camera_error = {};
        cfg.robot_error.j2_deg = INFINITY;
        QVERIFY_EXCEPTION_THROWN(PickingCell(sampleCell(), cfg), std::invalid_argument);
    }
};

QTEST_GUILESS_MAIN(WorldErrorsTest)
#include "WorldErrorsTest.moc"

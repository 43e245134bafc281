// Issue 11, "one cell description": the cell `visguide run` builds (SampleCell), the Studio's
// simulated cell (StudioSession's StudioCell) and the cell's CameraRig are all made from one
// description, the built-in sample cell (samples/cell/cell.json), and not from copies of their
// own (the Studio's table used to stand at z = 110 mm with a 22 mm TOOL and its own gripper).
// A cell file given instead (visguide-studio --cell) is the one the Studio uses.
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>
#include <nlohmann/json.hpp>

#include "StudioCell.h"
#include "StudioSession.h"
#include "cell/SampleCell.h"
#include "cellfile/CellFile.h"
#include "cellfile/SampleCellDescription.h"
#include "limits/TextInput.h"

using namespace visguide;
using namespace visguide::ui;

class SampleCellSharedTest : public QObject {
    Q_OBJECT

  private slots:
    void runStudioAndRig_areTheOneSampleCell_issue11() {
        const CellDescription& d = sampleCellDescription();
        const SampleCell run = SampleCell::build({});  // `visguide run`'s cell, before its classes
        QTemporaryDir dir;
        StudioSession studio(dir.filePath("models.db"));
        const StudioCell& sc = studio.cell();
        const CameraRig rig = d.cameraRig(std::make_shared<Scene>());

        // The robot and its TOOL.
        QCOMPARE(QString::fromStdString(run.robot.name), QString::fromStdString(d.robot_model));
        QCOMPARE(QString::fromStdString(sc.robot->model().name),
                 QString::fromStdString(d.robot_model));
        QVERIFY(run.X_flange_tool.isApprox(d.X_flange_tool));
        QVERIFY(sc.robot->tool().isApprox(d.X_flange_tool));
        QVERIFY(d.X_flange_tool.isApprox(Location::trans(0, 0, 150)));
        // The table.
        QCOMPARE(run.table_z, d.tableZ());
        QCOMPARE(sc.scene->table_z, d.tableZ());
        QCOMPARE(studio.calibration().table_z, d.tableZ());  // the Studio calibrated on it
        // The camera: the same pixel for the same base point, in all three.
        for (const Eigen::Vector3d& p :
             {Eigen::Vector3d(450, 0, 0), Eigen::Vector3d(300, -100, 3.5),
              Eigen::Vector3d(590, 120, 0)}) {
            const Eigen::Vector2d uv = d.cameraModel().project(p);
            QVERIFY((run.camera.project(p) - uv).norm() < 1e-9);
            QVERIFY((sc.camera.project(p) - uv).norm() < 1e-9);
            QVERIFY((rig.model("cam1").project(p) - uv).norm() < 1e-9);
        }
        // The lighting: the same image of the empty table.
        Scene empty;
        empty.table_z = d.tableZ();
        const cv::Mat a = SceneRenderer(run.camera, run.render).render(empty);
        Scene& table = *sc.scene;
        const Scene kept = table;
        table.parts.clear();
        const cv::Mat b = sc.grab();
        table = kept;
        const cv::Mat c = rig.source("cam1").grab();
        QCOMPARE(cv::norm(a, b, cv::NORM_INF), 0.0);
        QCOMPARE(cv::norm(a, c, cv::NORM_INF), 0.0);
        // The gripper: the robot's hardware and the settings the operator starts with.
        QCOMPARE(sc.robot->gripper().maxStroke(), d.gripper.max_stroke_mm);
        QCOMPARE(sc.robot->gripper().fingerWidth(), d.gripper.finger_width_mm);
        QCOMPARE(sc.robot->gripper().fingerHeight(), d.gripper.finger_height_mm);
        QCOMPARE(studio.gripper().opening_mm, d.gripper.opening_mm);
        QCOMPARE(studio.gripper().finger_width_mm, d.gripper.finger_width_mm);
        QCOMPARE(studio.gripper().safety_margin_mm, d.gripper.safety_margin_mm);
        // The safe point.
        QVERIFY(studio.safePoint().isApprox(d.X_base_safe));
        // The belt `run` carries its parts on.
        QCOMPARE(run.description.belt.width_mm, d.belt.width_mm);
        QVERIFY(run.description.belt.direction_base.isApprox(d.belt.direction_base));
        // And the Studio's conveyor page runs the same description.
        QCOMPARE(QString::fromStdString(studio.cellDescription().source),
                 QString::fromStdString(d.source));
    }

    void studio_takesAnotherCellFile() {
        // A cell whose table stands 25 mm higher (safe point raised with it): the Studio's table,
        // camera and calibration follow the file, not a constant.
        nlohmann::json doc = nlohmann::json::parse(
            readTextFileBounded(VISGUIDE_SAMPLES_DIR "/cell/cell.json", "sample cell"));
        doc["camera"]["table_z"] = 25;
        doc["robot"]["safe"]["z"] = 190;
        QTemporaryDir dir;
        const QString path = dir.filePath("raised-cell.json");
        std::ofstream(path.toStdString()) << doc.dump(2);
        const CellDescription raised = CellFile::load(path.toStdString());
        StudioSession studio(dir.filePath("models.db"), raised);
        QCOMPARE(studio.scene().table_z, 25.0);
        QCOMPARE(studio.calibration().table_z, 25.0);
        QCOMPARE(QString::fromStdString(studio.cellDescription().source), path);
        // The Studio started with the sample cell on the same database: its stored calibration
        // is for another table, so it is measured again rather than used.
        StudioSession sample(dir.filePath("models.db"));
        QCOMPARE(sample.calibration().table_z, 0.0);
    }
};

QTEST_MAIN(SampleCellSharedTest)
#include "SampleCellSharedTest.moc"

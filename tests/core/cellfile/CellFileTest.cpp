// CellFile: the one reader of cell files, on the sample cell's cell.json and on broken copies
// of it (issue 11, "one cell description"): every kind of bad field is refused with one line
// that names the file and the field.
#include <QtTest>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cellfile/CellFile.h"
#include "cellfile/SampleCellDescription.h"
#include "limits/TextInput.h"
#include "scene/Scene.h"

using namespace visguide;
using json = nlohmann::json;

namespace {

const std::string kSampleCell = VISGUIDE_SAMPLES_DIR "/cell/cell.json";

json sampleJson() { return json::parse(readTextFileBounded(kSampleCell, "sample cell")); }

// `doc` with the value at JSON pointer `ptr` replaced (or removed when `value` is discarded).
json with(json doc, const std::string& ptr, const json& value) {
    const json::json_pointer p(ptr);
    if (value.is_discarded()) {
        doc.at(p.parent_pointer()).erase(p.back());
    } else {
        doc[p] = value;
    }
    return doc;
}

json removed() { return json(json::value_t::discarded); }

void writeText(const QString& path, const std::string& text) {
    std::ofstream out(path.toStdString(), std::ios::binary | std::ios::trunc);
    out << text;
}

}  // namespace

class CellFileTest : public QObject {
    Q_OBJECT

  private slots:
    void sampleFile_readsAsDocumented() {
        const CellDescription c = CellFile::load(kSampleCell);
        QCOMPARE(QString::fromStdString(c.source), QString::fromStdString(kSampleCell));
        QCOMPARE(QString::fromStdString(c.robot_model), QString("cobra-s800"));
        QVERIFY(c.X_flange_tool.isApprox(Location::trans(0, 0, 150), 1e-12));
        QVERIFY(c.X_base_safe.isApprox(Location::trans(450, -260, 190, 0, 180, 90), 1e-12));
        QCOMPARE(c.tableZ(), 0.0);
        QCOMPARE(c.camera.x, 450.0);
        QCOMPARE(c.camera.height_mm, 800.0);
        QCOMPARE(c.camera.mm_per_px, 0.25);
        QCOMPARE(c.camera.width, 1280);
        QCOMPARE(c.camera.height, 1024);
        // The point under the camera is the image centre (pixel centres at integers).
        QVERIFY(
            (c.cameraModel().project(Eigen::Vector3d(450, 0, 0)) - Eigen::Vector2d(639.5, 511.5))
                .norm() < 1e-9);
        QCOMPARE(c.belt.speed_mm_s, 100.0);
        QVERIFY(c.belt.direction_base.isApprox(Eigen::Vector2d(0, 1)));
        QCOMPARE(c.belt.counts_per_mm, 20.0);
        QCOMPARE(c.belt.lateral_centre_mm, 450.0);
        QCOMPARE(c.belt.width_mm, 150.0);
        QCOMPARE(c.belt.entry_along_mm, -170.0);
        QCOMPARE(c.gripper.fingers, 2);
        QCOMPARE(c.gripper.max_stroke_mm, 50.0);
        QCOMPARE(c.gripper.finger_width_mm, 4.0);
        QCOMPARE(c.gripper.finger_height_mm, 8.0);
        QCOMPARE(c.gripper.opening_mm, 18.0);
        QCOMPARE(c.gripper.safety_margin_mm, 1.0);
        QCOMPARE(QString::fromStdString(c.polarity), QString("dark-on-bright"));
        QCOMPARE(c.render.gradient, 0.1);
        QCOMPARE(c.render.blur_sigma_px, 0.6);
        QCOMPARE(c.render.noise_sigma, 1.0);
        QCOMPARE(c.render.texture_grey, 1.5);
    }

    void builtInSampleCell_isTheFilesText() {
        // Compiled in from samples/cell/cell.json: the same bytes, so the same description.
        QCOMPARE(QString::fromStdString(sampleCellText()),
                 QString::fromStdString(readTextFileBounded(kSampleCell, "sample cell")));
        const CellDescription& built_in = sampleCellDescription();
        const CellDescription file = CellFile::load(kSampleCell);
        QVERIFY(built_in.X_flange_tool.isApprox(file.X_flange_tool));
        QCOMPARE(built_in.tableZ(), file.tableZ());
        QCOMPARE(built_in.gripper.opening_mm, file.gripper.opening_mm);
    }

    void cameraRig_isTheCellsCamera() {
        const CellDescription& c = sampleCellDescription();
        const CameraRig rig = c.cameraRig(std::make_shared<Scene>());
        QCOMPARE(rig.names(), std::vector<std::string>{"cam1"});
        QCOMPARE(rig.source("cam1").size(), cv::Size(c.camera.width, c.camera.height));
        QVERIFY(rig.model("cam1").X_base_cam.isApprox(c.cameraModel().X_base_cam));
        QVERIFY_EXCEPTION_THROWN(c.cameraRig(nullptr), std::invalid_argument);
    }

    void badField_isRefusedNamingFileAndField_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("field");  // what the message must name
        const json good = sampleJson();
        auto row = [&](const char* name, const json& doc, const char* field) {
            QTest::newRow(name) << QString::fromStdString(doc.dump(2)) << QString(field);
        };
        row("unknown section", with(good, "/lights", json::object()), "\"lights\"");
        row("unknown key in belt", with(good, "/belt/speed", 100), "\"speed\" in belt");
        row("unknown key in robot.tool", with(good, "/robot/tool/w", 1), "robot.tool");
        row("unknown key in camera", with(good, "/camera/focal", 8), "\"focal\" in camera");
        row("unknown key in render", with(good, "/render/glare", 1), "\"glare\" in render");
        row("missing section", with(good, "/gripper", removed()), "gripper is missing");
        row("missing robot.model", with(good, "/robot/model", removed()), "robot.model is missing");
        row("missing tool.z", with(good, "/robot/tool/z", removed()), "robot.tool.z is missing");
        row("missing camera.table_z", with(good, "/camera/table_z", removed()),
            "camera.table_z is missing");
        row("missing belt.width_mm", with(good, "/belt/width_mm", removed()),
            "belt.width_mm is missing");
        row("missing gripper.opening_mm", with(good, "/gripper/opening_mm", removed()),
            "gripper.opening_mm is missing");
        row("string for a number", with(good, "/belt/counts_per_mm", "20"),
            "belt.counts_per_mm must be a number");
        row("null for a number", with(good, "/gripper/finger_width_mm", nullptr),
            "gripper.finger_width_mm must be a number");
        row("section not an object", with(good, "/belt", json::array()),
            "belt must be a JSON object");
        row("unknown robot", with(good, "/robot/model", "cobra-s900"), "robot.model");
        row("safe point out of reach", with(good, "/robot/safe/z", 300), "robot.safe");
        row("three fingers", with(good, "/gripper/fingers", 3), "gripper.fingers");
        row("opening beyond the stroke", with(good, "/gripper/opening_mm", 60),
            "gripper.opening_mm");
        row("negative margin", with(good, "/gripper/safety_margin_mm", -1),
            "gripper.safety_margin_mm");
        row("zero finger width", with(good, "/gripper/finger_width_mm", 0),
            "gripper.finger_width_mm must be > 0");
        row("belt direction zero", with(with(good, "/belt/direction_x", 0), "/belt/direction_y", 0),
            "belt.direction");
        row("belt too fast", with(good, "/belt/speed_mm_s", 5000), "belt.speed_mm_s");
        row("camera mm_per_px zero", with(good, "/camera/mm_per_px", 0), "camera.mm_per_px");
        row("render polarity", with(good, "/render/polarity", "grey"), "render.polarity");
        // Numbers JSON cannot hold as finite doubles: refused when parsed, naming the file.
        std::string huge = good.dump(2);
        huge.replace(huge.find("\"height_mm\": 800"), 16, "\"height_mm\": 1e999");
        QTest::newRow("non-finite number")
            << QString::fromStdString(huge) << QString("not a finite number");
        QTest::newRow("not JSON") << QString("{\"robot\": ") << QString("not valid JSON");
        QTest::newRow("not an object") << QString("[1, 2]") << QString("must be a JSON object");
        QTest::newRow("nested too deep")
            << QString::fromStdString(std::string(200, '[') + std::string(200, ']'))
            << QString("nests");
    }

    void badField_isRefusedNamingFileAndField() {
        QFETCH(QString, text);
        QFETCH(QString, field);
        QTemporaryDir dir;
        const QString path = dir.path() + "/bad-cell.json";
        writeText(path, text.toStdString());
        try {
            (void)CellFile::load(path.toStdString());
            QFAIL("expected a CellFileError");
        } catch (const CellFileError& e) {
            const QString m = e.what();
            QVERIFY2(m.startsWith(path + ":"), qPrintable(m));
            QVERIFY2(m.contains(field), qPrintable(m));
            QVERIFY2(!m.contains('\n'), qPrintable(m));
        }
    }

    void missingFile_isRefusedNamingIt() {
        try {
            (void)CellFile::load("/nonexistent/cell.json");
            QFAIL("expected a CellFileError");
        } catch (const CellFileError& e) {
            QVERIFY(QString(e.what()).startsWith("/nonexistent/cell.json:"));
        }
    }
};

QTEST_GUILESS_MAIN(CellFileTest)
#include "CellFileTest.moc"

// The Calibration object: the vision frame vis and to.cam = X_base_vis derived from the fitted
// map, pixel <-> vis <-> base consistency, angle conversion, and the YAML file with its errors.
#include <QtTest>
#include <cmath>
#include <fstream>
#include <regex>

#include "calib/Calibration.h"
#include "calib/CalibrationFit.h"

using visguide::Calibration;
using visguide::CalibrationFit;
using visguide::CalibrationModel;
using visguide::CalibrationPair;
using visguide::Location;

Q_DECLARE_METATYPE(Calibration)

namespace {

Eigen::Matrix3d similarity(double s, double deg, bool mirror, double tx, double ty) {
    const double c = std::cos(deg * M_PI / 180), sn = std::sin(deg * M_PI / 180);
    Eigen::Matrix2d R;
    R << c, -sn, sn, c;
    Eigen::Matrix3d H = Eigen::Matrix3d::Identity();
    H.topLeftCorner<2, 2>() = s * R * Eigen::Vector2d(1, mirror ? -1 : 1).asDiagonal();
    H.topRightCorner<2, 1>() = Eigen::Vector2d(tx, ty);
    return H;
}

Calibration make(CalibrationModel model, const Eigen::Matrix3d& H, double table_z = 0) {
    Calibration cal;
    cal.model = model;
    cal.H_base_px = H;
    cal.table_z = table_z;
    cal.image_width = 1280;  // the size these maps are probed over (probePixels)
    cal.image_height = 1024;
    return cal;
}

Calibration fitted() {
    std::vector<CalibrationPair> pairs;
    const Eigen::Matrix3d H = similarity(0.25, 12, true, 290, 128);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            const Eigen::Vector2d uv(50 + 390.0 * i, 40 + 310.0 * j);
            pairs.push_back(
                {uv, (H * uv.homogeneous()).hnormalized() + Eigen::Vector2d(0.01 * i, -0.01 * j)});
        }
    Calibration cal =
        CalibrationFit::fit(pairs, CalibrationModel::Similarity, -12.5, 1280, 1024, "cam2");
    return cal;
}

std::vector<Eigen::Vector2d> probePixels() {
    return {{0, 0}, {1279, 0}, {0, 1023}, {1279, 1023}, {639.5, 511.5}, {100.25, 900.75}};
}

void writeFile(const QString& path, const std::string& text) {
    std::ofstream out(path.toStdString(), std::ios::binary);
    out << text;
}

std::string replaceLine(std::string yaml, const std::string& key, const std::string& line) {
    const auto at = yaml.find(key + ":");
    if (at == std::string::npos) return yaml;
    const auto end = yaml.find('\n', at);
    return yaml.replace(at, end - at, line);
}

// A calibration file exactly as `visguide calibrate --pairs samples/cell/calib_pairs.csv` wrote it
// before regions of interest, lenses and unknown image sizes: it must keep loading unchanged.
const char* const kFileOfBefore = R"(%YAML:1.0
---
# VisGuide camera-robot calibration, the paper's to.cam[cam]. H_base_px maps pixels (u, v, 1) to base mm (x, y, 1).
camera_name: cam1
model: similarity
image_width: 1280
image_height: 1024
table_z: 0.
H_base_px: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 2.4999512139650948e-01, -6.0785178190093096e-06,
       2.9013350189443759e+02, -6.0785178190127790e-06,
       -2.4999512139650945e-01, 1.2787704127667114e+02, 0., 0., 1. ]
rms_mm: 1.5856068146236364e-02
residuals_mm: [ 2.0870218126420877e-02, 1.3254322593050158e-02,
    1.4634778615767133e-02, 1.5497997701076557e-03,
    1.2558842953492038e-02, 1.0400835571692711e-02,
    2.7097041050729923e-02, 5.9069111767451393e-03,
    1.2767827625440532e-02, 1.9478734371279578e-02,
    6.8841112356251124e-03, 2.0596707943381226e-02,
    9.0152977943274981e-03, 1.8445147068448065e-02,
    6.3465624629619787e-03, 1.5431736351881687e-02,
    2.9164507269661178e-02, 1.5554984739557557e-02,
    1.0892522223261390e-02, 7.2673023105800554e-03,
    1.9359873540179439e-02, 1.7762352321760863e-02 ]
# Derived from H_base_px (not read back): X_base_vis as V+ x, y, z, yaw, pitch, roll
X_base_vis: [ 2.9013350189443759e+02, 1.2787704127667114e+02, 0., 0., 0.,
    -1.3931208525604780e-03 ]
mm_per_px: 2.4999512147040767e-01
reflected: 1
)";

}  // namespace

class CalibrationTest : public QObject {
    Q_OBJECT

  private slots:
    // Global rows: every test below that QFETCH_GLOBALs runs once per map.
    void initTestCase_data() {
        QTest::addColumn<Calibration>("cal");
        QTest::addColumn<bool>("reflected");
        Eigen::Matrix3d affine;
        affine << 0.251, 0.012, 290.0, -0.008, -0.247, 128.0, 0, 0, 1;
        Eigen::Matrix3d homography;
        homography << 0.25, 0.01, 290.0, 0.005, -0.25, 128.0, 2e-5, -1.5e-5, 1;
        QTest::newRow("similarity mirrored yaw 0")
            << make(CalibrationModel::Similarity, similarity(0.25, 0, true, 290, 128)) << true;
        QTest::newRow("similarity mirrored yaw 135")
            << make(CalibrationModel::Similarity, similarity(0.25, 135, true, -40, 300), 7.5)
            << true;
        QTest::newRow("similarity upright yaw -90")
            << make(CalibrationModel::Similarity, similarity(0.4, -90, false, 10, 20), -3) << false;
        QTest::newRow("affine mirrored") << make(CalibrationModel::Affine, affine, 2) << true;
        QTest::newRow("homography mirrored")
            << make(CalibrationModel::Homography, homography) << true;
        QTest::newRow("fitted, table below base") << fitted() << true;
    }

    void X_base_vis_isZUpRotationAtPixelOrigin() {
        QFETCH_GLOBAL(Calibration, cal);
        QFETCH_GLOBAL(bool, reflected);
        QCOMPARE(cal.reflected(), reflected);
        const Location X = cal.X_base_vis();
        // A rotation about z only: the z axis stays up (vis is z-up like the base).
        QVERIFY((X.rotation().col(2) - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
        QVERIFY(std::abs(X.translation().z() - cal.table_z) < 1e-12);
        const Eigen::Vector2d origin = cal.pixelToBase({0, 0});
        QVERIFY((X.translation().head<2>() - origin).norm() < 1e-9);
        // x_vis along +u.
        const Eigen::Vector2d along_u = cal.pixelToVis({400, 0});
        QVERIFY(along_u.x() > 0 && std::abs(along_u.y()) < 1e-9);
        // y_vis along -v when mirrored, +v otherwise (for the linear models, everywhere).
        const Eigen::Vector2d down_v = cal.pixelToVis({0, 300});
        QVERIFY(reflected ? down_v.y() < 0 : down_v.y() > 0);
    }

    void pixelToVis_thenX_base_vis_equalsPixelToBase() {
        QFETCH_GLOBAL(Calibration, cal);
        const Location X_base_vis = cal.X_base_vis();
        for (const auto& uv : probePixels()) {
            const Eigen::Vector2d p_vis = cal.pixelToVis(uv);
            const Eigen::Vector3d p_base = X_base_vis * Eigen::Vector3d(p_vis.x(), p_vis.y(), 0);
            QVERIFY((p_base.head<2>() - cal.pixelToBase(uv)).norm() < 1e-9);
            QVERIFY(std::abs(p_base.z() - cal.table_z) < 1e-12);
            QVERIFY((cal.visToPixel(p_vis) - uv).norm() < 1e-7);
            QVERIFY((cal.baseToPixel(cal.pixelToBase(uv)) - uv).norm() < 1e-7);
        }
    }

    void angles_followTheMapAndRoundTrip() {
        QFETCH_GLOBAL(Calibration, cal);
        for (const auto& uv : probePixels())
            for (double a : {0.0, 30.0, 90.0, -135.0, 180.0}) {
                // The vis angle of a pixel direction is the direction between two mapped points.
                const double rad = a * M_PI / 180;
                const Eigen::Vector2d step = 1e-4 * Eigen::Vector2d(std::cos(rad), std::sin(rad));
                const Eigen::Vector2d d = cal.pixelToVis(uv + step) - cal.pixelToVis(uv - step);
                const double expected = std::atan2(d.y(), d.x()) * 180 / M_PI;
                const double got = cal.pixelAngleToVisDeg(uv, a);
                QVERIFY2(std::abs(visguide::wrapDeg(got - expected)) < 1e-6,
                         qPrintable(QString("%1 vs %2").arg(got).arg(expected)));
                QVERIFY(std::abs(visguide::wrapDeg(cal.visAngleToPixelDeg(uv, got) - a)) < 1e-9);
            }
    }

    void angles_mirroredCamera_turnTheOtherWay() {
        // yaw 0, mirrored: +u is +x_vis and +v is -y_vis, so an image angle (from +u towards
        // +v, clockwise on screen) is the negative vis angle (CCW).
        const Calibration cal =
            make(CalibrationModel::Similarity, similarity(0.25, 0, true, 290, 128));
        QVERIFY(std::abs(cal.pixelAngleToVisDeg({10, 10}, 30) + 30) < 1e-12);
        QVERIFY(std::abs(cal.pixelAngleToVisDeg({10, 10}, 90) + 90) < 1e-12);
        QVERIFY(std::abs(cal.visAngleToPixelDeg({10, 10}, -45) - 45) < 1e-12);
        const Calibration upright =
            make(CalibrationModel::Similarity, similarity(0.25, 0, false, 290, 128));
        QVERIFY(std::abs(upright.pixelAngleToVisDeg({10, 10}, 30) - 30) < 1e-12);
    }

    void mmPerPixel_isScaleAtCentre() {
        const Calibration cal =
            make(CalibrationModel::Similarity, similarity(0.25, 33, true, 0, 0));
        QVERIFY(std::abs(cal.mmPerPixel() - 0.25) < 1e-12);
        QVERIFY(std::abs(fitted().mmPerPixel() - 0.25) < 1e-4);
    }

    void yaml_roundTripsExactly() {
        QFETCH_GLOBAL(Calibration, cal);
        Calibration in = cal;
        in.residuals_mm = {0.1, 1.0 / 3.0, 2e-17};
        in.rms_mm = std::sqrt(2.0) / 10;
        in.camera_name = "belt cam";
        in.image_width = 640;
        in.image_height = 480;
        const Calibration out = Calibration::fromYaml(in.toYaml());
        QCOMPARE(out.model, in.model);
        QCOMPARE(out.H_base_px, in.H_base_px);
        QCOMPARE(out.table_z, in.table_z);
        QCOMPARE(out.image_width, 640);
        QCOMPARE(out.image_height, 480);
        QCOMPARE(out.rms_mm, in.rms_mm);
        QCOMPARE(out.residuals_mm, in.residuals_mm);
        QCOMPARE(out.camera_name, in.camera_name);
        QVERIFY(out.X_base_vis().isApprox(in.X_base_vis(), 1e-12, 1e-12));

        QTemporaryDir dir;
        const QString path = dir.filePath("cal.yml");
        in.save(path.toStdString());
        const Calibration loaded = Calibration::load(path.toStdString());
        QCOMPARE(loaded.H_base_px, in.H_base_px);
        QCOMPARE(loaded.residuals_mm, in.residuals_mm);
        // Only the file itself is left behind, no temporary.
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
    }

    void fileOfBefore_loadsUnchanged() {
        const Calibration cal = Calibration::fromYaml(kFileOfBefore);
        QCOMPARE(cal.model, CalibrationModel::Similarity);
        QCOMPARE(cal.image_width, 1280);
        QCOMPARE(cal.image_height, 1024);
        QCOMPARE(cal.H_base_px(0, 2), 2.9013350189443759e+02);
        QCOMPARE(cal.residuals_mm.size(), size_t{22});
        QVERIFY(cal.roi.isWholeImage());
        QVERIFY(std::abs(cal.mmPerPixel() - 2.4999512147040767e-01) < 1e-15);
        // Written again, it is the same file (nothing new is added for a calibration of before).
        QCOMPARE(QString::fromStdString(cal.toYaml()), QString(kFileOfBefore));
    }

    void unknownImageSize_roundTripsAsZero() {
        QFETCH_GLOBAL(Calibration, cal);
        Calibration in = cal;
        in.image_width = in.image_height = 0;
        in.pairs_centre_px = Eigen::Vector2d(600.25, 480.5);
        const std::string yaml = in.toYaml();
        QVERIFY(yaml.find("image_width: 0") != std::string::npos);
        const Calibration out = Calibration::fromYaml(yaml);
        QVERIFY(!out.imageSizeKnown());
        QCOMPARE(*out.pairs_centre_px, *in.pairs_centre_px);
        QCOMPARE(out.imageCentre(), Eigen::Vector2d(600.25, 480.5));
        QCOMPARE(out.mmPerPixel(), in.mmPerPixel());
    }

    void unknownImageSize_badCombinations_areRefused_data() {
        QTest::addColumn<QString>("width");
        QTest::addColumn<QString>("height");
        QTest::addColumn<QString>("model");
        QTest::addColumn<QString>("fragment");
        QTest::newRow("width only") << "0"
                                    << "1024"
                                    << "similarity"
                                    << "must both be known or both 0";
        QTest::newRow("height only") << "1280"
                                     << "0"
                                     << "similarity"
                                     << "must both be known or both 0";
        QTest::newRow("negative") << "-1"
                                  << "-1"
                                  << "similarity"
                                  << "not a positive image size";
        QTest::newRow("homography without a centre") << "0"
                                                     << "0"
                                                     << "homography"
                                                     << "pairs_centre_px";
    }
    void unknownImageSize_badCombinations_areRefused() {
        QFETCH(QString, width);
        QFETCH(QString, height);
        QFETCH(QString, model);
        QFETCH(QString, fragment);
        std::string yaml =
            replaceLine(kFileOfBefore, "image_width", "image_width: " + width.toStdString());
        yaml = replaceLine(yaml, "image_height", "image_height: " + height.toStdString());
        if (model == "homography") yaml = replaceLine(yaml, "model", "model: homography");
        try {
            Calibration::fromYaml(yaml);
            QFAIL("fromYaml succeeded");
        } catch (const std::runtime_error& e) {
            QVERIFY2(QString(e.what()).contains(fragment), e.what());
        }
    }

    void unknownImageSize_similarityWithoutCentre_loads() {
        std::string yaml = replaceLine(kFileOfBefore, "image_width", "image_width: 0");
        yaml = replaceLine(yaml, "image_height", "image_height: 0");
        const Calibration cal = Calibration::fromYaml(yaml);
        QVERIFY(!cal.imageSizeKnown());
        // Its scale is the same everywhere, so there is no centre to need.
        QVERIFY(std::abs(cal.mmPerPixel() - 2.4999512147040767e-01) < 1e-15);
    }

    void roi_roundTripsThroughYaml() {
        Calibration in = fitted();
        in.roi = visguide::RegionOfInterest::parsePolygon("10,12.5,1200,20,1279,1023,0,1000");
        const std::string yaml = in.toYaml();
        QVERIFY(yaml.find("roi_polygon:") != std::string::npos);
        const Calibration out = Calibration::fromYaml(yaml);
        QVERIFY(out.roi == in.roi);
        QVERIFY(Calibration::fromYaml(fitted().toYaml()).roi.isWholeImage());
    }

    void roi_badInFile_isRefusedNamingTheKey_data() {
        QTest::addColumn<QString>("line");
        QTest::addColumn<QString>("fragment");
        QTest::newRow("not a sequence") << "roi_polygon: 5"
                                        << "key 'roi_polygon' is not a sequence";
        QTest::newRow("a word") << "roi_polygon: [ 0, 0, 10, x, 5, 5 ]"
                                << "holds a non-number";
        QTest::newRow("odd count") << "roi_polygon: [ 0, 0, 10, 0, 5 ]"
                                   << "not U,V pairs";
        QTest::newRow("two vertices") << "roi_polygon: [ 0, 0, 10, 0 ]"
                                      << "at least 3 vertices";
        QTest::newRow("crossing") << "roi_polygon: [ 0, 0, 10, 10, 10, 0, 0, 10 ]"
                                  << "cross";
        QTest::newRow("outside the image") << "roi_polygon: [ 0, 0, 1300, 0, 5, 5 ]"
                                           << "vertex 2 (1300, 0) is outside the 1280x1024 image";
    }
    void roi_badInFile_isRefusedNamingTheKey() {
        QFETCH(QString, line);
        QFETCH(QString, fragment);
        const std::string yaml = std::string(kFileOfBefore) + line.toStdString() + "\n";
        try {
            Calibration::fromYaml(yaml);
            QFAIL("fromYaml succeeded");
        } catch (const std::runtime_error& e) {
            QVERIFY2(QString(e.what()).contains(fragment), e.what());
            QVERIFY2(QString(e.what()).contains("roi_polygon"), e.what());
        }
    }

    void yaml_isOpenCvFileStorage() {
        const std::string yaml = fitted().toYaml();
        QVERIFY(yaml.rfind("%YAML:1.0", 0) == 0);
        QVERIFY(yaml.find("H_base_px: !!opencv-matrix") != std::string::npos);
        QVERIFY(yaml.find("model: similarity") != std::string::npos);
    }

    void load_errorsNameFileAndProblem_data() {
        QTest::addColumn<QString>("content");  // "" means: no file at all
        QTest::addColumn<QString>("fragment");
        const std::string good = fitted().toYaml();
        auto q = [](const std::string& s) { return QString::fromStdString(s); };
        QTest::newRow("missing file") << QString() << "no such file";
        QTest::newRow("empty file") << " \n"
                                    << "is empty";
        QTest::newRow("not YAML") << "{{{ this is : not [ yaml"
                                  << "line 1: '{{{ this is : not [ yaml' is not 'key: value'";
        QTest::newRow("YAML scalar") << "%YAML:1.0\n---\n42\n"
                                     << "line 3: '42' is not 'key: value'";
        QTest::newRow("YAML sequence") << "%YAML:1.0\n---\n- 42\n"
                                       << "is not OpenCV FileStorage YAML (no top-level map)";
        QTest::newRow("missing H_base_px")
            << q(replaceLine(good, "H_base_px", "H_other: !!opencv-matrix"))
            << "missing key 'H_base_px'";
        QTest::newRow("missing model")
            << q(replaceLine(good, "model", "modl: similarity")) << "missing key 'model'";
        QTest::newRow("unknown model") << q(replaceLine(good, "model", "model: projective"))
                                       << "unknown calibration model 'projective'";
        QTest::newRow("missing table_z")
            << q(replaceLine(good, "table_z", "tablez: 0")) << "missing key 'table_z'";
        QTest::newRow("table_z not a number")
            << q(replaceLine(good, "table_z", "table_z: high")) << "key 'table_z' is not a number";
        QTest::newRow("table_z infinite")
            << q(replaceLine(good, "table_z", "table_z: .Inf")) << "key 'table_z' is not finite";
        QTest::newRow("rms NaN") << q(replaceLine(good, "rms_mm", "rms_mm: .NaN"))
                                 << "key 'rms_mm' is not finite";
        QTest::newRow("bad image width") << q(replaceLine(good, "image_width", "image_width: -5"))
                                         << "not a positive image size";
        QTest::newRow("missing residuals") << q(replaceLine(good, "residuals_mm", "resid: [ 0.1,"))
                                           << "missing key 'residuals_mm'";
        QTest::newRow("missing camera name")
            << q(replaceLine(good, "camera_name", "cam: x")) << "missing key 'camera_name'";
        // Issue 12: a 20000x20000 calibration made train and locate run for minutes at 12 GB; a
        // deeply nested YAML overflowed OpenCV's recursive parser.
        QTest::newRow("image over 100 MP")
            << q(replaceLine(replaceLine(good, "image_width", "image_width: 20000"), "image_height",
                             "image_height: 20000"))
            << "image size 20000x20000 is over the limit of 100 megapixels";
        QTest::newRow("image side over the limit")
            << q(replaceLine(good, "image_width", "image_width: 1000000")) << "at most 100000";
        QTest::newRow("flow nesting bomb")
            << "%YAML:1.0\n---\na: " + QString(100000, '[') + QString(100000, ']') + "\n"
            << "line 3: a flow sequence holds a nested '['";
        QTest::newRow("dash nesting bomb")
            << "%YAML:1.0\n---\na:\n  " + QString("- ").repeated(20000) + "1\n"
            << "line 4: '" + QString("- ").repeated(20) + "...' is not a number";
        // Issue 12, found by fuzz_calibration_yaml: OpenCV allocates rows x cols before it
        // reads the data, so a huge "rows" asked for 48 GB (ASan: out of memory).
        QTest::newRow("matrix rows huge")
            << q(std::regex_replace(good, std::regex("rows: 3"), "rows: 4000000000"))
            << "key 'H_base_px' must have rows and cols with at most 9 elements";
        QTest::newRow("matrix rows not a number")
            << q(std::regex_replace(good, std::regex("rows: 3"), "rows: \xc5\xc5\xc5 3"))
            << "holds a non-ASCII byte outside a quoted string";
        QTest::newRow("matrix rows not a whole number")
            << q(std::regex_replace(good, std::regex("rows: 3"), "rows: 2.5"))
            << "key 'H_base_px' must have rows and cols";
        // Found by fuzz_calibration_yaml: OpenCV 4.6's YAML reader loops forever on a '%'
        // directive inside a line.
        QTest::newRow("directive inside a line")
            << "%YAML:1.0\n camera%r%YAML:1.0\n:---\n# VisGuide camera-roo"
            << "line 2: holds '%' outside the %YAML header and comments";
        // Found by fuzz_calibration_yaml: it loops forever on an indented top-level key
        // followed by a bare "00e-"; refused by the subset check (limits/YamlSubset.h).
        QTest::newRow("indented top level, then a bare number")
            << "%YAML:1.0\n s:8\n00e-\n "
            << "line 2: indented deeper than its level";
        QTest::newRow("nesting over the limit") << [] {
            QString deep = "%YAML:1.0\n";
            for (int i = 0; i < 70; ++i) deep += QString(2 * i, ' ') + "k:\n";
            return deep + QString(140, ' ') + "v: 1\n";
        }() << "nests 65 levels deep, more than the limit of 64";
        QTest::newRow("matrix data short")
            << q(std::regex_replace(good, std::regex("rows: 3"), "rows: 2"))
            << "key 'H_base_px' holds 9 numbers, not rows x cols = 6";
    }
    void load_errorsNameFileAndProblem() {
        QFETCH(QString, content);
        QFETCH(QString, fragment);
        QTemporaryDir dir;
        const QString path = dir.filePath("broken.yml");
        if (!content.isNull()) writeFile(path, content.toStdString());
        try {
            Calibration::load(path.toStdString());
            QFAIL("load succeeded");
        } catch (const std::runtime_error& e) {
            const QString msg = e.what();
            QVERIFY2(msg.contains(path), qPrintable(msg));
            if (!fragment.isEmpty()) QVERIFY2(msg.contains(fragment), qPrintable(msg));
        }
    }

    void load_matrixErrors_data() {
        QTest::addColumn<QString>("matrix");
        QTest::addColumn<QString>("fragment");
        QTest::newRow("singular") << "[ 1., 2., 0., 2., 4., 0., 0., 0., 1. ]"
                                  << "singular";
        QTest::newRow("non-finite") << "[ 1., 0., .NaN, 0., 1., 0., 0., 0., 1. ]"
                                    << "is not finite";
        QTest::newRow("projective row in a similarity")
            << "[ 1., 0., 0., 0., 1., 0., 0.001, 0., 1. ]"
            << "must end in the row 0 0 1";
        QTest::newRow("shear in a similarity") << "[ 1., 0.5, 0., 0., 1., 0., 0., 0., 1. ]"
                                               << "not a similarity";
    }
    void load_matrixErrors() {
        QFETCH(QString, matrix);
        QFETCH(QString, fragment);
        std::string yaml = fitted().toYaml();
        const auto at = yaml.find("data: [", yaml.find("H_base_px"));
        const auto end = yaml.find(']', at);
        yaml.replace(at, end + 1 - at, "data: " + matrix.toStdString());
        try {
            Calibration::fromYaml(yaml);
            QFAIL("fromYaml succeeded");
        } catch (const std::runtime_error& e) {
            QVERIFY2(QString(e.what()).contains(fragment), e.what());
            QVERIFY2(QString(e.what()).contains("H_base_px"), e.what());
        }
    }

    void load_homographyWhoseHorizonCrossesTheImage_isRefused_issue12() {
        // w = 0.001 u - 0.5 vanishes at u = 500: those pixels have no place on the table.
        std::string yaml = replaceLine(fitted().toYaml(), "model", "model: homography");
        const auto at = yaml.find("data: [", yaml.find("H_base_px"));
        yaml.replace(at, yaml.find(']', at) + 1 - at,
                     "data: [ 1., 0., 0., 0., 1., 0., 0.001, 0., -0.5 ]");
        try {
            Calibration::fromYaml(yaml);
            QFAIL("fromYaml succeeded");
        } catch (const std::runtime_error& e) {
            QVERIFY2(QString(e.what()).contains("horizon crosses the 1280x1024 image"), e.what());
        }
        // The same map on an image left of u = 500 is fine.
        yaml = replaceLine(yaml, "image_width", "image_width: 400");
        QVERIFY(!Calibration::fromYaml(yaml).horizonCrossesImage());
    }

    void load_wrongMatrixSize_isRejected() {
        std::string yaml = fitted().toYaml();
        yaml = replaceLine(yaml, "   rows", "   rows: 1");
        yaml = replaceLine(yaml, "   cols", "   cols: 9");
        QVERIFY_EXCEPTION_THROWN(Calibration::fromYaml(yaml), std::runtime_error);
    }

    void save_unwritableDirectory_throwsAndNamesPath() {
        try {
            fitted().save("/nonexistent-dir/cal.yml");
            QFAIL("save succeeded");
        } catch (const std::runtime_error& e) {
            QVERIFY2(QString(e.what()).contains("/nonexistent-dir/cal.yml"), e.what());
        }
    }
};

QTEST_GUILESS_MAIN(CalibrationTest)
#include "CalibrationTest.moc"

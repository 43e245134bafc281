// LensModel (issue 10): undistorting points inverts OpenCV's distortion model to 1e-6 px over
// the whole image for a real, strongly barrelled lens (OpenCV's own calibration of its left*.jpg
// series, shipped by Debian's opencv-doc) and for the other coefficient counts; the YAML round
// trip is exact and reads OpenCV's sample output; every bad lens is refused with one line.
#include <QtTest>
#include <opencv2/calib3d.hpp>

#include "camera/LensModel.h"

using namespace visguide;

namespace {

const char* kOpencvLens = "/usr/share/doc/opencv-doc/examples/data/left_intrinsics.yml";

// A lens like that series' camera (k1 -0.28 at 640x480: 20 px of barrel at the corners).
LensModel barrel() {
    LensModel lens;
    lens.camera_matrix = cv::Matx33d(533.0, 0, 342.3, 0, 533.1, 233.9, 0, 0, 1);
    lens.distortion = {-0.2838, 0.0517, 0.0011, -0.0001, 0.1059};
    lens.image_width = 640;
    lens.image_height = 480;
    return lens;
}

std::vector<cv::Point2d> imageGrid(int w, int h, int step) {
    std::vector<cv::Point2d> p;
    for (int v = 0; v <= h - 1; v += step)
        for (int u = 0; u <= w - 1; u += step) p.emplace_back(u, v);
    p.emplace_back(w - 1, h - 1);
    p.emplace_back(0.25, h - 1.5);
    return p;
}

QString errorOf(const LensModel& lens) {
    try {
        lens.validate();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return {};
}

}  // namespace

Q_DECLARE_METATYPE(LensModel)

class LensModelTest : public QObject {
    Q_OBJECT

  private slots:
    void undistortThenDistort_isIdentity_data() {
        QTest::addColumn<LensModel>("lens");
        QTest::newRow("5 coefficients, barrel") << barrel();
        LensModel four = barrel();
        four.distortion = {-0.2, 0.03, 0.001, 0.0005};
        QTest::newRow("4 coefficients") << four;
        LensModel eight = barrel();
        eight.distortion = {0.1, -0.05, 0.0005, -0.0003, 0.01, 0.05, -0.02, 0.005};
        QTest::newRow("8 coefficients, rational, pincushion") << eight;
        LensModel none = barrel();
        none.distortion = {0, 0, 0, 0, 0};
        QTest::newRow("no distortion") << none;
    }
    void undistortThenDistort_isIdentity() {
        QFETCH(LensModel, lens);
        QVERIFY(errorOf(lens).isEmpty());
        const std::vector<cv::Point2d> raw = imageGrid(lens.image_width, lens.image_height, 40);
        const std::vector<cv::Point2d> und = lens.undistortPoints(raw);
        const std::vector<cv::Point2d> back = lens.distortPoints(und);
        QCOMPARE(back.size(), raw.size());
        double worst = 0, moved = 0;
        for (size_t i = 0; i < raw.size(); ++i) {
            worst = std::max(worst, cv::norm(back[i] - raw[i]));
            moved = std::max(moved, cv::norm(und[i] - raw[i]));
        }
        QVERIFY2(worst < 1e-6, qPrintable(QString("round trip off by %1 px").arg(worst)));
        if (lens.distortion[0] == 0)
            QVERIFY(moved < 1e-9);  // no distortion: nothing moves
        else
            QVERIFY2(moved > 5, qPrintable(QString("only %1 px of distortion").arg(moved)));
        // One point at a time gives the same.
        const Eigen::Vector2d one = lens.undistortPoint({raw[7].x, raw[7].y});
        QVERIFY(std::abs(one.x() - und[7].x) < 1e-12 && std::abs(one.y() - und[7].y) < 1e-12);
    }

    // The principal point does not move; a barrel lens pulls the image in, so undistorting
    // pushes the corners out.
    void barrel_pushesCornersOutward_andKeepsThePrincipalPoint() {
        const LensModel lens = barrel();
        const cv::Point2d c(342.3, 233.9);
        const auto und = lens.undistortPoints({c, {0, 0}, {639, 479}});
        QVERIFY(cv::norm(und[0] - c) < 1e-9);
        QVERIFY(cv::norm(und[1] - c) > cv::norm(cv::Point2d(0, 0) - c) + 10);
        QVERIFY(cv::norm(und[2] - c) > cv::norm(cv::Point2d(639, 479) - c) + 10);
    }

    void yaml_roundTripsExactly() {
        LensModel in = barrel();
        in.rms_px = 0.18357122771606091;
        const LensModel out = LensModel::fromYaml(in.toYaml(), "test");
        QVERIFY(out == in);
        QTemporaryDir dir;
        const std::string path = dir.filePath("lens.yml").toStdString();
        in.save(path);
        QVERIFY(LensModel::load(path) == in);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
    }

    void opencvSampleOutput_loads() {
        QVERIFY2(QFile::exists(kOpencvLens),
                 "opencv-doc is not installed (resources/bootstrap.sh)");
        const LensModel lens = LensModel::load(kOpencvLens);
        QCOMPARE(lens.image_width, 640);
        QCOMPARE(lens.image_height, 480);
        QCOMPARE(lens.camera_matrix(0, 0), 5.3591573396163199e+02);
        QCOMPARE(lens.distortion.size(), size_t{5});
        QCOMPARE(lens.distortion[0], -2.6637260909660682e-01);
        QCOMPARE(lens.rms_px, 3.9259098975581364e-01);  // its avg_reprojection_error
    }

    void badLens_isRefusedWithTheReason_data() {
        QTest::addColumn<LensModel>("lens");
        QTest::addColumn<QString>("fragment");
        LensModel l = barrel();
        l.camera_matrix(0, 0) = 0;
        QTest::newRow("fx zero") << l << "must be positive";
        l = barrel();
        l.camera_matrix(1, 1) = std::nan("");
        QTest::newRow("fy NaN") << l << "non-finite";
        l = barrel();
        l.camera_matrix(2, 0) = 0.1;
        QTest::newRow("bottom row") << l << "[fx s cx; 0 fy cy; 0 0 1]";
        l = barrel();
        l.distortion = {0.1, 0.2, 0.3};
        QTest::newRow("3 coefficients") << l << "3 distortion coefficients";
        l = barrel();
        l.distortion.clear();
        QTest::newRow("no coefficients") << l << "0 distortion coefficients";
        l = barrel();
        l.distortion[1] = INFINITY;
        QTest::newRow("infinite k2") << l << "not finite";
        l = barrel();
        l.image_width = 0;
        QTest::newRow("no image size") << l << "image size 0x480";
    }
    void badLens_isRefusedWithTheReason() {
        QFETCH(LensModel, lens);
        QFETCH(QString, fragment);
        const QString err = errorOf(lens);
        QVERIFY2(err.contains(fragment), qPrintable(err));
        QVERIFY(!err.contains('\n'));
    }

    void badFile_isRefusedNamingIt_data() {
        QTest::addColumn<QString>("content");
        QTest::addColumn<QString>("fragment");
        const QString good = QString::fromStdString(barrel().toYaml());
        QTest::newRow("empty") << ""
                               << "is empty";
        QTest::newRow("not YAML") << "{{{ [ nope"
                                  << "line 1: '{{{ [ nope' is not 'key: value'";
        QTest::newRow("no top-level map") << "%YAML:1.0\n- 1\n"
                                          << "is not OpenCV FileStorage YAML (no top-level map)";
        QTest::newRow("no camera matrix") << QString(good).replace("camera_matrix", "camera_mat")
                                          << "missing key 'camera_matrix'";
        QTest::newRow("no distortion") << QString(good).replace("distortion_coefficients", "dist")
                                       << "missing key 'distortion_coefficients'";
        QTest::newRow("no width") << QString(good).replace("image_width", "width")
                                  << "missing key 'image_width'";
        QTest::newRow("bad width") << QString(good).replace("image_width: 640", "image_width: 6.5")
                                   << "not a positive image size";
        // Issue 12: a lens file went to OpenCV's recursive YAML parser unchecked (a calibration
        // file did not), so a deeply nested one overflowed the stack.
        QTest::newRow("flow nesting bomb")
            << "%YAML:1.0\n---\na: " + QString(100000, '[') + QString(100000, ']') + "\n"
            << "line 3: a flow sequence holds a nested '['";
        // Issue 12: OpenCV allocates rows x cols before it reads the data.
        QTest::newRow("matrix rows huge")
            << QString(good).replace(QRegularExpression("rows: 3\\b"), "rows: 4000000000")
            << "key 'camera_matrix' must have rows and cols with at most 14 elements";
        QTest::newRow("dash nesting bomb")
            << "%YAML:1.0\n---\na:\n  " + QString("- ").repeated(20000) + "1\n"
            << "line 4: '" + QString("- ").repeated(20) + "...' is not a number";
        // Found by fuzz_calibration_yaml (the same reader): OpenCV 4.6 loops forever on it.
        QTest::newRow("indented top level, then a bare number")
            << "%YAML:1.0\n s:8\n00e-\n "
            << "line 2: indented deeper than its level";
    }
    // Issue 12: the lens file was read without a bound (calibrate --lens /dev/zero never ended).
    void endlessFile_isRefusedAfterTheLimit() {
        if (!QFile::exists("/dev/zero")) QSKIP("no /dev/zero here");
        try {
            LensModel::load("/dev/zero");
            QFAIL("load succeeded");
        } catch (const std::runtime_error& e) {
            QVERIFY2(QString(e.what()).contains("/dev/zero"), e.what());
            QVERIFY2(QString(e.what()).contains("limit"), e.what());
        }
    }
    void badFile_isRefusedNamingIt() {
        QFETCH(QString, content);
        QFETCH(QString, fragment);
        QTemporaryDir dir;
        const QString path = dir.filePath("lens.yml");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(content.toUtf8());
        f.close();
        try {
            LensModel::load(path.toStdString());
            QFAIL("load succeeded");
        } catch (const std::runtime_error& e) {
            QVERIFY2(QString(e.what()).contains(fragment), e.what());
            QVERIFY2(QString(e.what()).contains(path), e.what());
            QVERIFY(!QString(e.what()).contains('\n'));
        }
        QVERIFY_EXCEPTION_THROWN(LensModel::load(dir.filePath("none.yml").toStdString()),
                                 std::runtime_error);
    }
};

QTEST_GUILESS_MAIN(LensModelTest)
#include "LensModelTest.moc"

// LensCalibration (issue 10) on real photographs: OpenCV's chessboard series left01.jpg ...
// left14.jpg (no left10; 640x480, 9x6 inner corners), shipped by Debian's opencv-doc.
//  - All 13 views: the RMS against what OpenCV's own Python sample (samples/python/calibrate.py,
//    whose calls are repeated here) gets on the same images, about 0.2 px.
//  - Held out: calibrated on alternate views, the other views' corners reproject (board pose by
//    solvePnP, lens fixed) within 0.25 px (0.188 and 0.185 measured; 1.6 to 1.7 px with the
//    distortion left out), and undistorted they lie on straight lines (a pinhole camera images
//    the board's straight rows straight) to 0.12 px (0.09 measured; the raw corners 0.63 px).
//  - Ground truth: 9 views of a board rendered through a known lens (3x3 samples a pixel): the
//    camera matrix within 0.5% and 2 px, undistorted points within 0.05 px of the true lens's
//    up to a homography (0.012 px measured) and 0.25 px without (0.053 px).
//  - Bad input: views without the board, images of two sizes, board texts.
#include <QtTest>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <tuple>

#include "calib/LensCalibration.h"

using namespace visguide;

namespace {

const std::string kData = "/usr/share/doc/opencv-doc/examples/data/";
const std::vector<std::string> kViews = {"01", "02", "03", "04", "05", "06", "07",
                                         "08", "09", "11", "12", "13", "14"};
const ChessboardSpec kBoard{{9, 6}, 25.0};

struct Series {
    std::vector<cv::Mat> images;
    std::vector<std::string> names;
};

Series series(const std::function<bool(int)>& take = [](int) { return true; }) {
    Series s;
    for (int i = 0; i < int(kViews.size()); ++i)
        if (take(i)) {
            s.names.push_back("left" + kViews[i] + ".jpg");
            s.images.push_back(cv::imread(kData + s.names.back(), cv::IMREAD_GRAYSCALE));
        }
    return s;
}

// OpenCV's samples/python/calibrate.py on the same images: findChessboardCorners with its
// default flags, cornerSubPix 5x5 to 0.1 px or 30 iterations, calibrateCamera with no flags.
double opencvSampleRms() {
    const Series s = series();
    std::vector<std::vector<cv::Point2f>> img;
    std::vector<std::vector<cv::Point3f>> obj;
    for (const cv::Mat& g : s.images) {
        std::vector<cv::Point2f> c;
        if (!cv::findChessboardCorners(g, kBoard.inner_corners, c)) continue;
        cv::cornerSubPix(
            g, c, {5, 5}, {-1, -1},
            cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.1));
        img.push_back(c);
        obj.push_back(kBoard.boardPoints());
    }
    cv::Mat K, D;
    std::vector<cv::Mat> r, t;
    return cv::calibrateCamera(obj, img, {640, 480}, K, D, r, t);
}

// RMS distance of points from their total-least-squares line.
double lineRms(const std::vector<cv::Point2d>& p) {
    cv::Vec4d line;
    std::vector<cv::Point2f> pf(p.begin(), p.end());
    cv::fitLine(pf, line, cv::DIST_L2, 0, 1e-9, 1e-9);
    double ss = 0;
    for (const auto& q : p) {
        const double d = (q.x - line[2]) * line[1] - (q.y - line[3]) * line[0];
        ss += d * d;
    }
    return std::sqrt(ss / double(p.size()));
}

// RMS over every row and column of a view's corners of their straight-line residuals.
double straightness(const std::vector<cv::Point2d>& c, cv::Size n) {
    double ss = 0;
    int lines = 0;
    for (int r = 0; r < n.height; ++r) {
        std::vector<cv::Point2d> row(c.begin() + r * n.width, c.begin() + (r + 1) * n.width);
        ss += std::pow(lineRms(row), 2);
        ++lines;
    }
    for (int k = 0; k < n.width; ++k) {
        std::vector<cv::Point2d> col;
        for (int r = 0; r < n.height; ++r) col.push_back(c[size_t(r * n.width + k)]);
        ss += std::pow(lineRms(col), 2);
        ++lines;
    }
    return std::sqrt(ss / lines);
}

// A chessboard photographed through a known lens: 9x6 inner corners of 30 mm squares, a white
// margin of one square, a grey room beyond; each pixel the mean of 3x3 samples, each sample's
// ray the true lens's undistortion of its raw position, met with the board's plane.
struct TrueLens {
    LensModel lens;
    std::vector<cv::Point2d> rays;  // K^-1 undistort(p) per pixel centre, row by row
};

TrueLens trueLens() {
    TrueLens t;
    t.lens.camera_matrix = cv::Matx33d(800, 0, 331.5, 0, 805, 244.25, 0, 0, 1);
    t.lens.distortion = {-0.25, 0.08, 0.0008, -0.0005, 0.0};
    t.lens.image_width = 640;
    t.lens.image_height = 480;
    std::vector<cv::Point2d> px;
    for (int v = 0; v < 480; ++v)
        for (int u = 0; u < 640; ++u) px.emplace_back(u, v);
    const cv::Matx33d Kinv = t.lens.camera_matrix.inv();
    for (const cv::Point2d& q : t.lens.undistortPoints(px)) {
        const cv::Vec3d r = Kinv * cv::Vec3d(q.x, q.y, 1);
        t.rays.emplace_back(r[0], r[1]);
    }
    return t;
}

cv::Mat photograph(const TrueLens& t, double ax_deg, double ay_deg, const cv::Vec3d& at) {
    const double sq = 30, cx = 4 * sq, cy = 2.5 * sq;
    cv::Matx33d R;
    cv::Rodrigues(cv::Vec3d(ax_deg * CV_PI / 180, ay_deg * CV_PI / 180, 0.2), R);
    // Board (X, Y, 0) -> camera: R (X - centre) + at; as a homography of the normalised ray.
    const cv::Vec3d t0 = at - R * cv::Vec3d(cx, cy, 0);
    const cv::Matx33d H(R(0, 0), R(0, 1), t0[0], R(1, 0), R(1, 1), t0[1], R(2, 0), R(2, 1), t0[2]);
    const cv::Matx33d Hinv = H.inv();
    cv::Mat img(480, 640, CV_8UC1);
    for (int v = 0; v < 480; ++v)
        for (int u = 0; u < 640; ++u) {
            // The ray's change across the pixel, from its neighbours.
            auto ray = [&](int uu, int vv) {
                return t.rays[size_t(std::clamp(vv, 0, 479) * 640 + std::clamp(uu, 0, 639))];
            };
            const cv::Point2d r = ray(u, v), du = (ray(u + 1, v) - ray(u - 1, v)) * 0.5,
                              dv = (ray(u, v + 1) - ray(u, v - 1)) * 0.5;
            double sum = 0;
            for (int i = -1; i <= 1; ++i)
                for (int j = -1; j <= 1; ++j) {
                    const cv::Point2d s = r + du * (i / 3.0) + dv * (j / 3.0);
                    const cv::Vec3d b = Hinv * cv::Vec3d(s.x, s.y, 1);
                    const double X = b[0] / b[2], Y = b[1] / b[2];
                    double g = 140;  // the room
                    if (X > -2 * sq && X < 10 * sq && Y > -2 * sq && Y < 7 * sq) g = 225;  // margin
                    if (X > -sq && X < 9 * sq && Y > -sq && Y < 6 * sq)
                        g = (int(std::floor(X / sq)) + int(std::floor(Y / sq))) % 2 ? 225 : 25;
                    sum += g;
                }
            img.at<uchar>(v, u) = cv::saturate_cast<uchar>(sum / 9);
        }
    return img;
}

QString errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return {};
}

}  // namespace

class LensCalibrationTest : public QObject {
    Q_OBJECT

  private slots:
    void initTestCase() {
        QVERIFY2(QFile::exists(QString::fromStdString(kData + "left01.jpg")),
                 "opencv-doc's left*.jpg are not installed (resources/bootstrap.sh)");
    }

    void allViews_rmsAsGoodAsOpenCvsOwnSample() {
        const Series s = series();
        const LensCalibrationResult r = LensCalibration::calibrate(s.images, s.names, kBoard);
        QCOMPARE(r.used(), 13);
        const double sample = opencvSampleRms();
        qInfo("rms %.4f px over 13 views; OpenCV's Python sample on the same images %.4f px",
              r.lens.rms_px, sample);
        QVERIFY2(sample > 0.15 && sample < 0.25, qPrintable(QString::number(sample)));
        QVERIFY2(r.lens.rms_px < sample + 0.005, qPrintable(QString::number(r.lens.rms_px)));
        double worst_view = 0;
        for (const LensCalibrationView& v : r.views) worst_view = std::max(worst_view, v.rms_px);
        QVERIFY2(worst_view < 0.3, qPrintable(QString::number(worst_view)));
        // Against the calibration OpenCV's C++ sample wrote for this camera (left_intrinsics.yml,
        // with the aspect ratio fixed): the same camera within a percent and a few pixels.
        const LensModel theirs = LensModel::load(kData + "left_intrinsics.yml");
        QVERIFY(std::abs(r.lens.camera_matrix(0, 0) / theirs.camera_matrix(0, 0) - 1) < 0.01);
        QVERIFY(std::abs(r.lens.camera_matrix(1, 1) / theirs.camera_matrix(1, 1) - 1) < 0.01);
        QVERIFY(std::abs(r.lens.camera_matrix(0, 2) - theirs.camera_matrix(0, 2)) < 5);
        QVERIFY(std::abs(r.lens.camera_matrix(1, 2) - theirs.camera_matrix(1, 2)) < 5);
        QCOMPARE(r.lens.image_width, 640);
        QCOMPARE(r.lens.image_height, 480);
    }

    void heldOutViews_reprojectAndComeOutStraight_data() {
        QTest::addColumn<int>("parity");  // calibrated on the views of this index parity
        QTest::newRow("calibrated on 01 03 05 07 09 12 14") << 0;
        QTest::newRow("calibrated on 02 04 06 08 11 13") << 1;
    }
    void heldOutViews_reprojectAndComeOutStraight() {
        QFETCH(int, parity);
        const Series train = series([&](int i) { return i % 2 == parity; });
        const Series held = series([&](int i) { return i % 2 != parity; });
        const LensCalibrationResult r =
            LensCalibration::calibrate(train.images, train.names, kBoard);
        QCOMPARE(r.used(), int(train.images.size()));
        // The same pinhole camera without its distortion, for contrast.
        LensModel pinhole = r.lens;
        std::fill(pinhole.distortion.begin(), pinhole.distortion.end(), 0.0);

        double ss_lens = 0, ss_pinhole = 0, ss_straight = 0, ss_raw = 0;
        for (size_t i = 0; i < held.images.size(); ++i) {
            const std::vector<cv::Point2f> c =
                LensCalibration::findCorners(held.images[i], kBoard.inner_corners);
            QVERIFY2(!c.empty(), held.names[i].c_str());
            ss_lens += std::pow(LensCalibration::heldOutRms(r.lens, kBoard, c), 2);
            ss_pinhole += std::pow(LensCalibration::heldOutRms(pinhole, kBoard, c), 2);
            const std::vector<cv::Point2d> raw(c.begin(), c.end());
            ss_straight +=
                std::pow(straightness(r.lens.undistortPoints(raw), kBoard.inner_corners), 2);
            ss_raw += std::pow(straightness(raw, kBoard.inner_corners), 2);
        }
        const double n = double(held.images.size());
        const double lens = std::sqrt(ss_lens / n), pin = std::sqrt(ss_pinhole / n);
        const double straight = std::sqrt(ss_straight / n), raw = std::sqrt(ss_raw / n);
        qInfo(
            "%d held-out views: reprojection %.4f px (%.4f without distortion); rows and "
            "columns straight to %.4f px undistorted, %.4f px raw",
            int(n), lens, pin, straight, raw);
        QVERIFY2(lens < 0.25, qPrintable(QString::number(lens)));
        QVERIFY2(pin > 4 * lens, qPrintable(QString::number(pin)));
        QVERIFY2(straight < 0.12, qPrintable(QString::number(straight)));
        QVERIFY2(raw > 5 * straight, qPrintable(QString::number(raw)));
    }

    // Ground truth: views made through a known lens; the calibration finds that lens.
    void syntheticViews_recoverTheTrueLens() {
        const TrueLens truth = trueLens();
        const std::vector<std::tuple<double, double, cv::Vec3d>> poses = {
            {0, 0, {0, 0, 650}},       {25, 0, {0, 0, 700}},       {-25, 0, {-30, 20, 700}},
            {0, 25, {40, -20, 700}},   {0, -25, {-40, 30, 700}},   {15, 20, {-90, -60, 800}},
            {-15, -20, {90, 60, 800}}, {20, -15, {100, -70, 850}}, {-20, 15, {-100, 70, 850}}};
        std::vector<cv::Mat> images;
        std::vector<std::string> names;
        for (const auto& [ax, ay, at] : poses) {
            images.push_back(photograph(truth, ax, ay, at));
            names.push_back("view " + std::to_string(names.size() + 1));
        }
        const ChessboardSpec board{{9, 6}, 30.0};
        const LensCalibrationResult r = LensCalibration::calibrate(images, names, board);
        const cv::Matx33d& K = r.lens.camera_matrix;
        // Where the views saw the board: inside the hull of some view's corners.
        std::vector<std::vector<cv::Point2f>> hulls;
        for (const LensCalibrationView& v : r.views) {
            std::vector<cv::Point2f> h;
            cv::convexHull(v.corners, h);
            hulls.push_back(h);
        }
        std::vector<cv::Point2d> probe;
        for (int v = 0; v < 480; v += 12)
            for (int u = 0; u < 640; u += 16)
                for (const auto& h : hulls)
                    if (cv::pointPolygonTest(h, cv::Point2f(float(u), float(v)), false) >= 0) {
                        probe.emplace_back(u, v);
                        break;
                    }
        // Undistorted by the estimate and by the truth, the points must agree up to a
        // homography: that part (a principal point off by half a pixel, say, against a board
        // pose turned to match) is no distortion left in the image and the camera-robot fit
        // absorbs it; what is left over is.
        const std::vector<cv::Point2d> est = r.lens.undistortPoints(probe);
        const std::vector<cv::Point2d> tru = truth.lens.undistortPoints(probe);
        const cv::Mat H = cv::findHomography(est, tru, 0);
        std::vector<cv::Point2d> mapped;
        cv::perspectiveTransform(est, mapped, H);
        double worst = 0, ss = 0, worst_raw = 0;
        for (size_t i = 0; i < probe.size(); ++i) {
            const double d = cv::norm(mapped[i] - tru[i]);
            worst = std::max(worst, d);
            ss += d * d;
            worst_raw = std::max(worst_raw, cv::norm(est[i] - tru[i]));
        }
        const double rms = std::sqrt(ss / double(probe.size()));
        qInfo(
            "%d of %zu synthetic views; rms %.4f px; fx %.2f fy %.2f cx %.2f cy %.2f (true 800 "
            "805 331.5 244.25); undistorted points %.3f px RMS, %.3f px at worst from the "
            "truth's up to a homography (%.3f px without), over %zu points the boards covered",
            r.used(), images.size(), r.lens.rms_px, K(0, 0), K(1, 1), K(0, 2), K(1, 2), rms, worst,
            worst_raw, probe.size());
        QVERIFY(probe.size() > 500);
        QVERIFY(r.used() >= 8);
        QVERIFY2(r.lens.rms_px < 0.1, qPrintable(QString::number(r.lens.rms_px)));
        QVERIFY(std::abs(K(0, 0) / 800 - 1) < 0.005 && std::abs(K(1, 1) / 805 - 1) < 0.005);
        QVERIFY(std::abs(K(0, 2) - 331.5) < 2 && std::abs(K(1, 2) - 244.25) < 2);
        QVERIFY2(worst < 0.05, qPrintable(QString::number(worst)));
        QVERIFY2(worst_raw < 0.25, qPrintable(QString::number(worst_raw)));
    }

    void viewsWithoutTheBoard_areNamed_andTooFewRefused() {
        Series s = series([](int i) { return i < 3; });
        const cv::Mat blank(480, 640, CV_8UC1, cv::Scalar(128));
        s.images.push_back(blank);
        s.names.push_back("blank.png");
        const LensCalibrationResult r = LensCalibration::calibrate(s.images, s.names, kBoard);
        QCOMPARE(r.used(), 3);
        QVERIFY(!r.views[3].found);
        QCOMPARE(QString::fromStdString(r.views[3].name), QString("blank.png"));

        Series few = series([](int i) { return i < 2; });
        few.images.push_back(blank);
        few.names.push_back("blank.png");
        const QString err =
            errorOf([&] { LensCalibration::calibrate(few.images, few.names, kBoard); });
        QVERIFY2(
            err.contains("found in 2 of 3 images, at least 3 are needed (not found in blank.png)"),
            qPrintable(err));
        // A board named by its squares (10x7) instead of its inner corners is found nowhere.
        const Series three = series([](int i) { return i < 3; });
        const QString squares = errorOf([&] {
            LensCalibration::calibrate(three.images, three.names, {{10, 7}, 25.0});
        });
        QVERIFY2(squares.contains("found in 0 of 3 images"), qPrintable(squares));
    }

    void imagesOfTwoSizes_areRefused() {
        Series s = series([](int i) { return i < 3; });
        cv::Mat small;
        cv::resize(s.images[2], small, {320, 240});
        s.images[2] = small;
        const QString err = errorOf([&] { LensCalibration::calibrate(s.images, s.names, kBoard); });
        QVERIFY2(err.contains("left03.jpg is 320x240 but left01.jpg is 640x480"), qPrintable(err));
    }

    void boardText_isParsed_orRefused_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<int>("cols");  // 0: refused
        QTest::addColumn<int>("rows");
        QTest::newRow("9x6") << "9x6" << 9 << 6;
        QTest::newRow("capital X") << "7X5" << 7 << 5;
        QTest::newRow("no x") << "96" << 0 << 0;
        QTest::newRow("word") << "ninexsix" << 0 << 0;
        QTest::newRow("one row") << "9x1" << 0 << 0;
        QTest::newRow("negative") << "-9x6" << 0 << 0;
        QTest::newRow("too many") << "200x6" << 0 << 0;
        QTest::newRow("empty") << "" << 0 << 0;
    }
    void boardText_isParsed_orRefused() {
        QFETCH(QString, text);
        QFETCH(int, cols);
        QFETCH(int, rows);
        cv::Size n;
        const QString err = errorOf([&] { n = ChessboardSpec::parseCorners(text.toStdString()); });
        if (cols == 0) {
            QVERIFY2(err.contains("board '" + text + "'"), qPrintable(err));
        } else {
            QVERIFY2(err.isEmpty(), qPrintable(err));
            QCOMPARE(n, cv::Size(cols, rows));
        }
    }
};

QTEST_GUILESS_MAIN(LensCalibrationTest)
#include "LensCalibrationTest.moc"

// RectifiedView and the rectification of CalibratedImages (issue 10, perspective): a camera that
// does not look straight down sees a part larger near it than far from it and skewed between;
// rectified onto the table plane, every part is the trained one again, so the locator's
// similarity pose holds across the view and the scale it measures is the part's own.
#include <QtTest>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "calib/CalibratedImages.h"
#include "calib/CalibrationFit.h"
#include "calib/LensCalibration.h"
#include "calib/RectifiedView.h"
#include "camera/CameraModel.h"
#include "camera/SceneRenderer.h"
#include "scene/PartLibrary.h"
#include "scene/PolygonMoments.h"
#include "vision/ObjectFinder.h"
#include "vision/Segmenter.h"
#include "vision/ShapeModel.h"

using namespace visguide;
using V2 = Eigen::Vector2d;

namespace {

constexpr double kFaceZ = meccano::kThickness;  // the parts' top face: the calibrated plane

// A camera 600 mm above the table at 0.25 mm/px, turned `tilt_deg` about its own x axis.
CameraModel tiltedCamera(double tilt_deg) {
    CameraModel c = CameraModel::downLooking(450, 0, 0, 600, 0.25, 20);
    c.X_base_cam = c.X_base_cam * Location::rx(tilt_deg);
    return c;
}

// The camera's exact plane map as a calibration (no pairs fitted: the test is of the view).
Calibration calibrationOf(const CameraModel& cam, bool rectify) {
    Calibration c;
    c.model = CalibrationModel::Homography;
    c.H_base_px = cam.planeToImage(kFaceZ).inverse();
    c.H_base_px /= c.H_base_px(2, 2);
    c.table_z = kFaceZ;
    c.image_width = cam.width;
    c.image_height = cam.height;
    c.rectify = rectify;
    return c;
}

RenderSettings renderSettings() {
    RenderSettings s;
    s.noise_sigma = 1.0;
    s.blur_sigma_px = 0.6;
    return s;
}

V2 backProject(const CameraModel& cam, const V2& uv) {
    return cam.backProject(uv, kFaceZ).head<2>();
}

// The face's centroid in base (outline minus holes): where the model frame of a part trained
// from a rectified image lies on it.
V2 faceCentroid(const ScenePart& p) {
    return PolygonMoments::of(p.outlineInBase(), p.holesInBase()).centroid();
}

// Heading in base (deg) of an image direction at uv, through the calibration of that image.
double baseHeadingDeg(const Calibration& c, const V2& uv, double angle_deg) {
    const double a = angle_deg * M_PI / 180;
    const V2 d = c.pixelToBase(uv + 0.5 * V2(std::cos(a), std::sin(a))) -
                 c.pixelToBase(uv - 0.5 * V2(std::cos(a), std::sin(a)));
    return std::atan2(d.y(), d.x()) * 180 / M_PI;
}

double wrapPeriod(double deg, double period) {
    double r = std::fmod(deg, period);
    if (r > period / 2) r -= period;
    if (r <= -period / 2) r += period;
    return r;
}

struct LocateErrors {
    int found = 0, present = 0, false_reports = 0;
    double worst_mm = 0, worst_deg = 0, worst_scale = 0;  // |scale - 1|
};

// Every sample class trained at the view's centre and located at 12 poses across the view of
// `cam`, through a calibration that rectifies or not.
LocateErrors locateAcrossTheView(const CameraModel& cam, bool rectify) {
    const CalibratedImages images(calibrationOf(cam, rectify));
    const Calibration& calib = images.calibration();
    const SceneRenderer renderer(cam, renderSettings());
    const std::vector<std::string> names = samplePartNames();
    const V2 centre = backProject(cam, {(cam.width - 1) / 2.0, (cam.height - 1) / 2.0});

    ObjectFinder finder;
    std::map<std::string, double> trained_offset_deg;  // the model's heading minus the part's
    for (const std::string& name : names) {
        Scene one;
        one.addPart(samplePart(name), {centre.x(), centre.y(), 0});
        const cv::Mat image = images(renderer.render(one));
        const ShapeModel model = ShapeModel::train(name, image, Segmenter());
        finder.addModel(model);
        const V2 uv(model.trainedOrigin().x, model.trainedOrigin().y);
        trained_offset_deg[name] = baseHeadingDeg(calib, uv, model.trainedAngleDeg());
    }

    Scene scene;
    const double us[] = {230, 500, 780, 1050}, vs[] = {190, 512, 830};
    int i = 0;
    for (const double v : vs)
        for (const double u : us) {
            const V2 xy = backProject(cam, {u, v});
            scene.addPart(samplePart(names[i % names.size()]), {xy.x(), xy.y(), 37.0 * i + 11});
            ++i;
        }
    const cv::Mat view = images(renderer.render(scene));
    const FindResult result = finder.find(view, images.roiMask(view.size()));

    LocateErrors e;
    e.present = static_cast<int>(scene.parts.size());
    std::vector<bool> matched(scene.parts.size(), false);
    for (const Instance& in : result.instances) {
        const V2 xy = calib.pixelToBase({in.u, in.v});
        int best = -1;
        for (size_t p = 0; p < scene.parts.size(); ++p)
            if (scene.parts[p].shape->name == in.model && !matched[p] &&
                (faceCentroid(scene.parts[p]) - xy).norm() < 5)
                best = static_cast<int>(p);
        if (best < 0) {
            ++e.false_reports;
            continue;
        }
        matched[size_t(best)] = true;
        ++e.found;
        const ScenePart& part = scene.parts[size_t(best)];
        e.worst_mm = std::max(e.worst_mm, (faceCentroid(part) - xy).norm());
        const double period = in.symmetry_order >= 2 ? 360.0 / in.symmetry_order : 360.0;
        const double heading = baseHeadingDeg(calib, {in.u, in.v}, in.angle_deg);
        e.worst_deg =
            std::max(e.worst_deg,
                     std::abs(wrapPeriod(
                         heading - part.pose.theta_deg - trained_offset_deg[in.model], period)));
        e.worst_scale = std::max(e.worst_scale, std::abs(in.scale - 1));
    }
    return e;
}

// opencv-doc's chessboard series (640x480, 9x6 inner corners), shipped by Debian.
const std::string kChessboards = "/usr/share/doc/opencv-doc/examples/data/";
const std::vector<std::string> kChessboardViews = {"01", "02", "03", "04", "05", "06", "07",
                                                   "08", "09", "11", "12", "13", "14"};
const ChessboardSpec kBoard{{9, 6}, 25.0};

cv::Mat chessboard(const std::string& view) {
    return cv::imread(kChessboards + "left" + view + ".jpg", cv::IMREAD_GRAYSCALE);
}

// RMS (px of `calib`'s image) of the board's corners found at `uv`, mapped through `calib`,
// against where they lie on the board.
double boardResidualPx(const Calibration& calib, const std::vector<cv::Point2f>& uv) {
    const std::vector<cv::Point3f> board = kBoard.boardPoints();
    double ss = 0;
    for (size_t k = 0; k < uv.size(); ++k)
        ss += (calib.pixelToBase({uv[k].x, uv[k].y}) - V2(board[k].x, board[k].y)).squaredNorm();
    return std::sqrt(ss / double(uv.size())) / calib.mmPerPixel();
}

}  // namespace

class RectifiedViewTest : public QObject {
    Q_OBJECT

  private slots:
    // The view is a similarity of the table plane that maps every source pixel where the
    // source's calibration does, keeps the scale at the centre, and holds the whole footprint.
    void view_mapsEverySourcePixelWhereTheCalibrationDoes() {
        const CameraModel cam = tiltedCamera(15);
        const Calibration source = calibrationOf(cam, true);
        const RectifiedView view = rectifiedView(source);
        const Calibration& c = view.calibration;
        QCOMPARE(c.model, CalibrationModel::Similarity);
        QVERIFY(c.mapProblem().empty());
        QVERIFY(!c.rectify && !c.lens);
        QVERIFY(std::abs(c.mmPerPixel() - source.mmPerPixel()) < 1e-9);
        QCOMPARE(c.reflected(), source.reflected());
        cv::RNG rng(3);
        for (int k = 0; k < 200; ++k) {
            const V2 q(rng.uniform(0.0, cam.width - 1.0), rng.uniform(0.0, cam.height - 1.0));
            const V2 p = view.toView(q);
            QVERIFY((view.toSource(p) - q).norm() < 1e-7);
            QVERIFY((c.pixelToBase(p) - source.pixelToBase(q)).norm() < 1e-7);
            QVERIFY(p.x() >= 1 - 1e-9 && p.y() >= 1 - 1e-9);
            QVERIFY(p.x() <= c.image_width - 2 + 1e-9 && p.y() <= c.image_height - 2 + 1e-9);
        }
        // The region of interest is the footprint: the four corners of the source image.
        QCOMPARE(c.roi.polygon().size(), size_t(4));
        QVERIFY(std::abs(c.roi.polygon()[2].x -
                         view.toView(V2(cam.width - 1, cam.height - 1)).x()) < 1e-9);
        // A region of the source maps vertex by vertex, and back.
        const RegionOfInterest r = RegionOfInterest::rectangle(100, 80, 600, 500);
        const RegionOfInterest in_view = view.toView(r);
        for (size_t k = 0; k < 4; ++k) {
            const V2 v(r.polygon()[k].x, r.polygon()[k].y);
            const V2 w(in_view.polygon()[k].x, in_view.polygon()[k].y);
            QVERIFY((view.toView(v) - w).norm() < 1e-9);
        }
        QCOMPARE(CalibratedImages(source).toSource(in_view).polygon().size(), size_t(4));
    }

    // A camera looking straight down gets its own image back, one pixel in.
    void view_ofAStraightDownCamera_isTheImageShiftedOnePixel() {
        const CameraModel cam = tiltedCamera(0);
        const RectifiedView view = rectifiedView(calibrationOf(cam, true));
        QCOMPARE(view.calibration.image_width, cam.width + 2);
        QCOMPARE(view.calibration.image_height, cam.height + 2);
        QVERIFY((view.toView(V2(10, 20)) - V2(11, 21)).norm() < 1e-6);
        cv::Mat image(cam.height, cam.width, CV_8UC1);
        cv::randu(image, 0, 256);
        const cv::Mat out = CalibratedImages(calibrationOf(cam, true))(image);
        QCOMPARE(out.size(), cv::Size(cam.width + 2, cam.height + 2));
        QCOMPARE(cv::norm(out(cv::Rect(1, 1, cam.width, cam.height)), image, cv::NORM_INF), 0.0);
    }

    void view_refusesWhatCannotBeRectified() {
        Calibration unknown_size = calibrationOf(tiltedCamera(10), true);
        unknown_size.image_width = unknown_size.image_height = 0;
        QVERIFY_EXCEPTION_THROWN(rectifiedView(unknown_size), std::invalid_argument);
        // Nearly grazing: the far edge of the view would need many times the image's pixels.
        const Calibration grazing = calibrationOf(tiltedCamera(72), true);
        QVERIFY_EXCEPTION_THROWN(rectifiedView(grazing), std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(CalibratedImages{grazing}, CalibratedImageError);
    }

    void rectify_roundTripsThroughTheYaml() {
        const Calibration c = calibrationOf(tiltedCamera(10), true);
        QVERIFY(Calibration::fromYaml(c.toYaml()).rectify);
        QVERIFY(!Calibration::fromYaml(calibrationOf(tiltedCamera(10), false).toYaml()).rectify);
        std::string yaml = c.toYaml();
        const size_t at = yaml.find("rectify: 1");
        QVERIFY(at != std::string::npos);
        QVERIFY_EXCEPTION_THROWN(
            Calibration::fromYaml(std::string(yaml).replace(at, 10, "rectify: 2")),
            std::runtime_error);
        std::string no_size = yaml;
        no_size.replace(no_size.find("image_width: 1280"), 17, "image_width: 0");
        no_size.replace(no_size.find("image_height: 1024"), 18, "image_height: 0");
        no_size.insert(no_size.find("rectify"), "pairs_centre_px: [ 640., 512. ]\n");
        QVERIFY_EXCEPTION_THROWN(Calibration::fromYaml(no_size), std::runtime_error);
    }

    // Real photographs of a tilted chessboard: the lens calibrated on the other views of the
    // series (this one held out), the board's plane map fitted from its undistorted corners,
    // and the photograph rectified onto the board with the lens in one remap. The corners found
    // again in the view lie where the view's similarity puts the board's, to about a tenth of a
    // pixel; in the photograph itself a similarity misses them by pixels (perspective, lens).
    void realChessboard_rectifiedWithItsLens_cornersOnTheBoardsGrid_data() {
        QTest::addColumn<QString>("view");
        for (const std::string& v : kChessboardViews)
            QTest::newRow(v.c_str()) << QString(v.c_str());
    }
    void realChessboard_rectifiedWithItsLens_cornersOnTheBoardsGrid() {
        QFETCH(QString, view);
        const cv::Mat photo = chessboard(view.toStdString());
        if (photo.empty()) QSKIP("opencv-doc's chessboard series is not installed");
        std::vector<cv::Mat> others;
        std::vector<std::string> names;
        for (const std::string& v : kChessboardViews)
            if (v != view.toStdString()) {
                others.push_back(chessboard(v));
                names.push_back("left" + v + ".jpg");
            }
        const LensModel lens = LensCalibration::calibrate(others, names, kBoard).lens;
        const std::vector<cv::Point2f> seen =
            LensCalibration::findCorners(photo, kBoard.inner_corners);
        QCOMPARE(seen.size(), size_t(54));
        const std::vector<cv::Point3f> board = kBoard.boardPoints();
        std::vector<CalibrationPair> pairs, raw_pairs;
        for (size_t k = 0; k < seen.size(); ++k) {
            const V2 xy(board[k].x, board[k].y);
            pairs.push_back({lens.undistortPoint({seen[k].x, seen[k].y}), xy});
            raw_pairs.push_back({{seen[k].x, seen[k].y}, xy});
        }
        Calibration c = CalibrationFit::fit(pairs, CalibrationModel::Homography, 0, photo.cols,
                                            photo.rows, "board");
        c.lens = lens;
        c.rectify = true;
        std::optional<CalibratedImages> images;
        try {
            images.emplace(c);
        } catch (const CalibratedImageError& e) {
            qInfo("left%s: %s", qPrintable(view), e.what());
            QVERIFY(std::string(e.what()).find("obliquely") != std::string::npos);
            return;  // the board seen so obliquely the view would be over 4x the photograph
        }
        const cv::Mat rectified = (*images)(photo);
        const std::vector<cv::Point2f> found =
            LensCalibration::findCorners(rectified, kBoard.inner_corners);
        QCOMPARE(found.size(), size_t(54));
        const double in_view = boardResidualPx(images->calibration(), found);
        const Calibration similarity = CalibrationFit::fit(raw_pairs, CalibrationModel::Similarity,
                                                           0, photo.cols, photo.rows, "board");
        const double as_seen = boardResidualPx(similarity, seen);
        qInfo(
            "left%s: view %dx%d, corners %.3f px off the board's grid rectified, %.3f px as "
            "photographed (a similarity)",
            qPrintable(view), rectified.cols, rectified.rows, in_view, as_seen);
        QVERIFY(in_view < 0.3);
        QVERIFY(as_seen > 4 * in_view);
    }

    // The sample classes trained at the centre of a tilted camera's view and located at 12
    // poses across it (the near and far edges about 10% apart in scale): rectified, every part
    // is found where it lies to a few hundredths of a millimetre, at its own scale; as the
    // camera sees them, the perspective bends the poses by tenths.
    void locate_acrossATiltedView_rectifiedIsExact_data() {
        QTest::addColumn<double>("tilt_deg");
        QTest::newRow("tilted 15 degrees") << 15.0;
        QTest::newRow("tilted 25 degrees") << 25.0;
    }
    void locate_acrossATiltedView_rectifiedIsExact() {
        QFETCH(double, tilt_deg);
        const CameraModel cam = tiltedCamera(tilt_deg);
        const Calibration seen = calibrationOf(cam, false);
        const double top = std::sqrt(std::abs(seen.jacobianBasePx({639.5, 0}).determinant()));
        const double bottom = std::sqrt(std::abs(seen.jacobianBasePx({639.5, 1023}).determinant()));
        qInfo("mm per px at the top and bottom rows: %.4f and %.4f", top, bottom);
        const LocateErrors raw = locateAcrossTheView(cam, false);
        const LocateErrors rect = locateAcrossTheView(cam, true);
        qInfo("as seen: %d of %d found, %d false, worst %.4f mm, %.4f deg, scale off %.4f",
              raw.found, raw.present, raw.false_reports, raw.worst_mm, raw.worst_deg,
              raw.worst_scale);
        qInfo("rectified: %d of %d found, %d false, worst %.4f mm, %.4f deg, scale off %.4f",
              rect.found, rect.present, rect.false_reports, rect.worst_mm, rect.worst_deg,
              rect.worst_scale);
        QCOMPARE(rect.found, rect.present);
        QCOMPARE(rect.false_reports, 0);
        QVERIFY(rect.worst_mm < 0.05);
        QVERIFY(rect.worst_deg < 0.1);
        QVERIFY(rect.worst_scale < 0.002);
        // What the rectification is for: without it the same scene is located worse.
        QVERIFY(raw.found < raw.present || raw.worst_mm > 3 * rect.worst_mm);
    }
};

QTEST_GUILESS_MAIN(RectifiedViewTest)
#include "RectifiedViewTest.moc"

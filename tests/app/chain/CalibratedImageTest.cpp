// Images meeting calibrations in the command line (issue 10), on the sample cell's LIG:
//  - a calibration from pairs alone knows no image size: `train` takes an image of another size
//    (it refused any but the invented 1280x1024 before), one with a known size still refuses it;
//  - a calibration's region of interest that leaves the image is refused;
//  - a calibration with a lens: the image is undistorted before anything reads pixels from it,
//    so training on a photograph through a strongly distorting lens puts the part's centre C
//    where an ideal camera sees it (the distortion moves it by about 14 px);
//  - a calibration that rectifies: a tilted camera's image is resampled onto the table plane
//    before training and locating, so a part away from where it was trained is located at its
//    own scale and place (and reported in the camera image's pixels).
#include <QRegularExpression>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "CliRunner.h"
#include "calib/Calibration.h"
#include "calib/CalibrationPairsCsv.h"
#include "camera/LensModel.h"

using visguide::Calibration;
using visguide::LensModel;

namespace {

// A tilted camera's view of a 1280x1024 image: the top edge narrower by `share` of the width on
// each side (ideal pixel -> tilted pixel).
cv::Matx33d keystone(double share) {
    const float w = 1280, h = 1024, d = static_cast<float>(share) * w;
    const cv::Point2f from[4] = {{0, 0}, {w, 0}, {w, h}, {0, h}};
    const cv::Point2f to[4] = {{d, 0}, {w - d, 0}, {w, h}, {0, h}};
    return cv::getPerspectiveTransform(from, to);
}

cv::Point2d apply(const cv::Matx33d& H, const cv::Point2d& p) {
    const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1);
    return {q[0] / q[2], q[1] / q[2]};
}

// C = (u, v) px from `train`'s line.
cv::Point2d trainedCentre(const CliRun& r) {
    const QRegularExpression re("model frame at C = \\(([-\\d.]+), ([-\\d.]+)\\) px");
    const auto m = re.match(QString::fromUtf8(r.out));
    if (!m.hasMatch()) return {-1e9, -1e9};
    return {m.captured(1).toDouble(), m.captured(2).toDouble()};
}

// A barrel lens whose principal point is far from the part at the image centre.
LensModel offAxisBarrel() {
    LensModel lens;
    lens.camera_matrix = cv::Matx33d(1200, 0, 300, 0, 1200, 250, 0, 0, 1);
    lens.distortion = {-0.25, 0.04, 0, 0, 0};
    lens.image_width = 1280;
    lens.image_height = 1024;
    return lens;
}

}  // namespace

class CalibratedImageTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString image_, cal_unknown_, cal_sized_;

    QString p(const QString& name) const { return dir_.filePath(name); }

  private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        image_ = p("lig.png");
        cal_unknown_ = p("cal-unknown.yml");
        cal_sized_ = p("cal-sized.yml");
        const QString pairs = samplesCell() + "/calib_pairs.csv";
        CliRun r;
        QStringList a{"render", "--scene", samplesCell() + "/train_LIG.json", "--out", image_};
        VG_OK(r, a);
        a = QStringList{"calibrate", "--pairs", pairs, "--out", cal_unknown_};
        VG_OK(r, a);
        a = QStringList{"calibrate", "--pairs",      pairs,      "--out",
                        cal_sized_,  "--image-size", "1280,1024"};
        VG_OK(r, a);
    }

    // Issue 10: "calibrate --pairs without --image-size silently records 1280x1024, and train
    // then refuses an image of any other size."
    void unknownSize_takesAnImageOfAnotherSize_knownSizeRefusesIt() {
        const cv::Mat full = cv::imread(image_.toStdString(), cv::IMREAD_GRAYSCALE);
        QCOMPARE(full.size(), cv::Size(1280, 1024));
        const QString crop = p("lig-crop.png");
        QVERIFY(cv::imwrite(crop.toStdString(), full(cv::Rect(140, 112, 1000, 800)).clone()));
        CliRun r;
        QStringList a{"train",   "--db", p("crop.db"), "--name",    "LIG",
                      "--image", crop,   "--calib",    cal_unknown_};
        VG_OK(r, a);
        // The part where it was, 140 and 112 px nearer the crop's origin.
        CliRun whole;
        a = QStringList{"train",   "--db", p("whole.db"), "--name",    "LIG",
                        "--image", image_, "--calib",     cal_unknown_};
        VG_OK(whole, a);
        const cv::Point2d c_crop = trainedCentre(r), c_whole = trainedCentre(whole);
        QVERIFY2(cv::norm(c_crop + cv::Point2d(140, 112) - c_whole) < 0.01,
                 qPrintable(QString::fromUtf8(r.out + whole.out)));

        const QStringList refused{"train",   "--db", p("sized.db"), "--name",  "LIG",
                                  "--image", crop,   "--calib",     cal_sized_};
        r = vg(refused);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.errLine().contains("image is 1000x800 but the calibration is for 1280x1024"),
                 qPrintable(r.errLine()));
        QVERIFY(!QFile::exists(p("sized.db")));
    }

    void roiLeavingTheImage_isRefused() {
        const QString cal = p("cal-roi.yml");
        CliRun r;
        QStringList a{"calibrate", "--pairs",       samplesCell() + "/calib_pairs.csv", "--out",
                      cal,         "--roi-polygon", "10,10,1200,10,1200,1000,10,1000"};
        VG_OK(r, a);
        // Inside the 1280x1024 image: taken.
        a = QStringList{"train",   "--db", p("roi-ok.db"), "--name", "LIG",
                        "--image", image_, "--calib",      cal};
        VG_OK(r, a);
        const cv::Mat full = cv::imread(image_.toStdString(), cv::IMREAD_GRAYSCALE);
        const QString crop = p("lig-small.png");
        QVERIFY(cv::imwrite(crop.toStdString(), full(cv::Rect(0, 0, 1100, 1024)).clone()));
        r = vg({"train", "--db", p("roi.db"), "--name", "LIG", "--image", crop, "--calib", cal});
        QCOMPARE(r.code, 2);
        QVERIFY2(
            r.errLine().contains("the calibration's region of interest: vertex 2 (1200, 10) is "
                                 "outside the 1100x1024 image"),
            qPrintable(r.errLine()));
        QCOMPARE(r.errLines(), 1);
        QVERIFY(!QFile::exists(p("roi.db")));
    }

    void lens_imageIsUndistortedBeforeTraining() {
        const LensModel lens = offAxisBarrel();
        const QString lens_path = p("lens.yml");
        lens.save(lens_path.toStdString());
        // The sample's pairs as that lens would have measured them, and the training image as
        // it would have photographed it: raw pixel q shows what the ideal camera shows at
        // undistort(q).
        std::vector<visguide::CalibrationPair> pairs =
            visguide::CalibrationPairsCsv::read((samplesCell() + "/calib_pairs.csv").toStdString());
        std::vector<cv::Point2d> ideal;
        for (const auto& pr : pairs) ideal.emplace_back(pr.uv.x(), pr.uv.y());
        const std::vector<cv::Point2d> seen = lens.distortPoints(ideal);
        for (size_t i = 0; i < pairs.size(); ++i) pairs[i].uv = {seen[i].x, seen[i].y};
        const QString raw_pairs = p("raw_pairs.csv");
        {
            QFile f(raw_pairs);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(QByteArray::fromStdString(visguide::CalibrationPairsCsv::format(pairs)));
        }
        const cv::Mat ideal_image = cv::imread(image_.toStdString(), cv::IMREAD_GRAYSCALE);
        std::vector<cv::Point2d> px;
        for (int v = 0; v < 1024; ++v)
            for (int u = 0; u < 1280; ++u) px.emplace_back(u, v);
        const std::vector<cv::Point2d> at = lens.undistortPoints(px);
        cv::Mat map_x(1024, 1280, CV_32FC1), map_y(1024, 1280, CV_32FC1);
        for (size_t i = 0; i < at.size(); ++i) {
            map_x.at<float>(int(px[i].y), int(px[i].x)) = float(at[i].x);
            map_y.at<float>(int(px[i].y), int(px[i].x)) = float(at[i].y);
        }
        cv::Mat raw_image;
        cv::remap(ideal_image, raw_image, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
        const QString raw_png = p("lig-raw.png");
        QVERIFY(cv::imwrite(raw_png.toStdString(), raw_image));

        const QString cal_lens = p("cal-lens.yml");
        CliRun r;
        QStringList a{"calibrate", "--pairs", raw_pairs, "--out", cal_lens, "--lens", lens_path};
        VG_OK(r, a);
        CliRun ideal_run, lens_run, naive_run;
        a = QStringList{"train",   "--db", p("ideal.db"), "--name",    "LIG",
                        "--image", image_, "--calib",     cal_unknown_};
        VG_OK(ideal_run, a);
        a = QStringList{"train",   "--db",  p("lens.db"), "--name", "LIG",
                        "--image", raw_png, "--calib",    cal_lens};
        VG_OK(lens_run, a);
        // The raw photograph read as if there were no lens: C is where the distortion put it.
        a = QStringList{"train",   "--db",  p("naive.db"), "--name",    "LIG",
                        "--image", raw_png, "--calib",     cal_unknown_};
        VG_OK(naive_run, a);
        const cv::Point2d c_ideal = trainedCentre(ideal_run), c_lens = trainedCentre(lens_run);
        const cv::Point2d c_naive = trainedCentre(naive_run);
        qInfo("C ideal (%.3f, %.3f), through the lens undistorted (%.3f, %.3f), raw (%.3f, %.3f)",
              c_ideal.x, c_ideal.y, c_lens.x, c_lens.y, c_naive.x, c_naive.y);
        QVERIFY2(cv::norm(c_lens - c_ideal) < 0.1, qPrintable(QString::fromUtf8(lens_run.out)));
        QVERIFY2(cv::norm(c_naive - c_ideal) > 5, qPrintable(QString::fromUtf8(naive_run.out)));

        // locate reads its image through calibratedImage too: the part is found where the
        // ideal camera sees it.
        r = vg({"locate", "--json", "--db", p("lens.db"), "--calib", cal_lens, "--image", raw_png});
        QVERIFY2(r.code == 0, qPrintable(r.errLine()));
        const nlohmann::json doc = nlohmann::json::parse(r.out.toStdString());
        QCOMPARE(int(doc["instances"].size()), 1);
        const cv::Point2d found(doc["instances"][0]["u"].get<double>(),
                                doc["instances"][0]["v"].get<double>());
        qInfo("located through the lens at (%.3f, %.3f)", found.x, found.y);
        QVERIFY2(cv::norm(found - c_ideal) < 0.1, qPrintable(QString::fromUtf8(r.out)));
    }

    // A camera tilted so the top of its view is 8% narrower each side than the bottom: the
    // sample pairs as it measures them, the LIG trained where the sample trains it and located
    // 300 px right and 250 px down of there. Rectified (`calibrate --rectify`), the part is
    // located where it lies to hundredths of a millimetre and at scale 1; as the camera sees
    // it, the perspective between the two places shows as a scale and a position error.
    void rectify_tiltedCamera_locatesAtThePartsOwnScaleAndPlace() {
        const cv::Matx33d H = keystone(0.08);
        std::vector<visguide::CalibrationPair> pairs =
            visguide::CalibrationPairsCsv::read((samplesCell() + "/calib_pairs.csv").toStdString());
        for (auto& pr : pairs) {
            const cv::Point2d q = apply(H, {pr.uv.x(), pr.uv.y()});
            pr.uv = {q.x, q.y};
        }
        const QString tilted_pairs = p("tilted_pairs.csv");
        {
            QFile f(tilted_pairs);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(QByteArray::fromStdString(visguide::CalibrationPairsCsv::format(pairs)));
        }
        const cv::Mat ideal = cv::imread(image_.toStdString(), cv::IMREAD_GRAYSCALE);
        const cv::Point2d shift(300, 250);
        cv::Mat moved;
        cv::warpAffine(ideal, moved, cv::Matx23d(1, 0, shift.x, 0, 1, shift.y), ideal.size(),
                       cv::INTER_LINEAR, cv::BORDER_REPLICATE);
        const QString train_png = p("tilted-train.png"), scene_png = p("tilted-scene.png");
        for (const auto& [from, to] : {std::pair{ideal, train_png}, std::pair{moved, scene_png}}) {
            cv::Mat tilted;
            cv::warpPerspective(from, tilted, H, from.size(), cv::INTER_LINEAR,
                                cv::BORDER_REPLICATE);
            QVERIFY(cv::imwrite(to.toStdString(), tilted));
        }

        CliRun r;
        QStringList a{"train",   "--db", p("ideal-lig.db"), "--name",  "LIG",
                      "--image", image_, "--calib",         cal_sized_};
        VG_OK(r, a);
        const cv::Point2d c_ideal = trainedCentre(r);
        const Calibration ideal_cal = Calibration::load(cal_sized_.toStdString());
        const Eigen::Vector2d truth_xy =
            ideal_cal.pixelToBase({c_ideal.x + shift.x, c_ideal.y + shift.y});
        const cv::Point2d truth_uv = apply(H, c_ideal + shift);

        struct Seen {
            double mm = 0, scale = 0, px = 0;
        };
        auto locateThrough = [&](bool rectify, Seen& s) {
            const QString tag = rectify ? "rect" : "seen";
            const QString cal = p("tilted-" + tag + ".yml"), db = p("tilted-" + tag + ".db");
            CliRun c;
            QStringList args{"calibrate", "--pairs",    tilted_pairs,   "--out",    cal,
                             "--model",   "homography", "--image-size", "1280,1024"};
            if (rectify) args << "--rectify";
            VG_OK(c, args);
            if (rectify) QVERIFY2(c.out.contains("rectified view"), c.out.constData());
            args = QStringList{"train",   "--db",    db,        "--name", "LIG",
                               "--image", train_png, "--calib", cal};
            VG_OK(c, args);
            args =
                QStringList{"locate", "--json", "--db", db, "--calib", cal, "--image", scene_png};
            VG_OK(c, args);
            const nlohmann::json doc = nlohmann::json::parse(c.out.toStdString());
            QCOMPARE(int(doc["instances"].size()), 1);
            const nlohmann::json& in = doc["instances"][0];
            s.mm = std::hypot(in["x"].get<double>() - truth_xy.x(),
                              in["y"].get<double>() - truth_xy.y());
            s.scale = std::abs(in["scale"].get<double>() - 1);
            s.px =
                std::hypot(in["u"].get<double>() - truth_uv.x, in["v"].get<double>() - truth_uv.y);
            QCOMPARE(doc["width"].get<int>(), 1280);
            // A region is given in the camera image's pixels, and refused beyond that image as
            // without rectification (the view's margin holds nothing the camera saw).
            const CliRun out = vg({"locate", "--db", db, "--calib", cal, "--image", scene_png,
                                   "--roi", "0,924,100,101"});
            QCOMPARE(out.code, 2);
            QVERIFY2(out.errLine().contains("outside"), qPrintable(out.errLine()));
        };
        Seen seen, rect;
        locateThrough(false, seen);
        if (QTest::currentTestFailed()) return;
        locateThrough(true, rect);
        if (QTest::currentTestFailed()) return;
        qInfo(
            "as seen: %.4f mm, scale off %.4f, %.3f px; rectified: %.4f mm, scale off %.4f, "
            "%.3f px",
            seen.mm, seen.scale, seen.px, rect.mm, rect.scale, rect.px);
        QVERIFY(rect.mm < 0.05);
        QVERIFY(rect.scale < 0.002);
        QVERIFY(rect.px < 0.3);  // u, v in the camera image's pixels
        QVERIFY(seen.mm > 3 * rect.mm);
        QVERIFY(seen.scale > 0.01);
    }

    // --rectify needs the image size (a calibration from pairs alone knows none), and a view
    // the camera sees too obliquely is refused; nothing is written either way.
    void rectify_withoutImageSizeOrTooOblique_isRefused() {
        const QString out = p("never.yml");
        CliRun r = vg({"calibrate", "--pairs", samplesCell() + "/calib_pairs.csv", "--out", out,
                       "--rectify"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.errLine().contains("--image-size"), qPrintable(r.errLine()));
        QVERIFY(!QFile::exists(out));
        // Pairs whose homography puts the far edge of the view nearly at the horizon.
        const QString steep = p("steep_pairs.csv");
        QFile f(steep);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(
            "u,v,x,y\n0,0,-2000,4000\n1279,0,2000,4000\n0,1023,-20,0\n1279,1023,20,0\n"
            "640,512,0,36\n");
        f.close();
        r = vg({"calibrate", "--pairs", steep, "--out", out, "--model", "homography",
                "--image-size", "1280,1024", "--rectify"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.errLine().contains("obliquely"), qPrintable(r.errLine()));
        QVERIFY(!QFile::exists(out));
    }

    // Issue 10: a backlit photograph of identical flat parts on a light table, with the
    // table's dark frame and the room in view (opencv-doc's pca_test1.jpg). `train` fitted the
    // belt model to the whole image, where the dark surroundings outweigh the table, and found
    // no part under the operator's pixel. With the table as the calibration's region of
    // interest, training and locating look inside it only; without one, the table is found by
    // itself (vision/BeltRegion).
    void lightTable_trainsAndLocatesInsideTheCalibrationRoi_data() {
        QTest::addColumn<QString>("roi");
        QTest::newRow("the table as the calibration's region") << "112,6,546,546";
        QTest::newRow("no region: the table found by itself") << "";
    }
    void lightTable_trainsAndLocatesInsideTheCalibrationRoi() {
        QFETCH(QString, roi);
        const QString photo = "/usr/share/doc/opencv-doc/examples/data/pca_test1.jpg";
        if (!QFile::exists(photo)) QSKIP("opencv-doc is not installed");
        const QString pairs = p("table_pairs.csv");
        QFile f(pairs);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("u,v,x,y\n0,0,0,0\n800,0,400,0\n0,600,0,-300\n800,600,400,-300\n");
        f.close();
        const QString cal = p("table" + QString::number(roi.size()) + ".yml"),
                      db = p("table" + QString::number(roi.size()) + ".db");
        CliRun r;
        QStringList a{"calibrate", "--pairs", pairs, "--out", cal, "--image-size", "800,600"};
        if (!roi.isEmpty()) a << "--roi" << roi;
        VG_OK(r, a);
        a = QStringList{"train", "--db",    db,  "--name", "BLADE",  "--image",
                        photo,   "--calib", cal, "--at",   "430,240"};
        VG_OK(r, a);
        const cv::Point2d c = trainedCentre(r);
        QVERIFY2(cv::norm(c - cv::Point2d(433.9, 239.6)) < 1.0,
                 qPrintable(QString::fromUtf8(r.out)));
        a = QStringList{"locate", "--json", "--db", db, "--calib", cal, "--image", photo};
        VG_OK(r, a);
        const nlohmann::json doc = nlohmann::json::parse(r.out.toStdString());
        // Six blades lie on the table (RealPhotoTest checks where).
        QVERIFY2(doc["instances"].size() == 6, r.out.constData());
        QCOMPARE(doc["belt_region_found"].get<bool>(), roi.isEmpty());
        bool trained_found = false;
        for (const nlohmann::json& i : doc["instances"])
            trained_found |=
                std::hypot(i["u"].get<double>() - c.x, i["v"].get<double>() - c.y) < 0.5;
        QVERIFY(trained_found);
    }
};

QTEST_GUILESS_MAIN(CalibratedImageTest)
#include "CalibratedImageTest.moc"

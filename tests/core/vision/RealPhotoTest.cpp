// Real photographs (issue 10): the locator on images no renderer made, from Debian's opencv-doc
// and python3-skimage packages (resources/bootstrap.sh installs them), with truth measured
// independently of VisGuide (tests/core/vision/photos/: the script that measured each truth file
// sits beside it), and scenes composed from real cut-outs laid at known poses on a real
// background, where the truth is the transform that laid them.
//
// Which data chose the parameters: the smarties photograph and the coins photograph were looked
// at while the real-image rules were written (silhouette edges, belt noise from belt pixels,
// verification at half resolution, glare); the composed scenes were written afterwards and not
// tuned on.
#include <Eigen/Core>
#include <QtTest>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "calib/CalibratedImages.h"
#include "vision/ObjectFinder.h"
#include "vision/ShapeModel.h"

using namespace visguide;

namespace {

const char* kOpencvData = "/usr/share/doc/opencv-doc/examples/data/";
const char* kSkimageData = "/usr/lib/python3/dist-packages/skimage/data/";

cv::Mat readGrey(const std::string& path) { return cv::imread(path, cv::IMREAD_GRAYSCALE); }

TrainingSelection at(double u, double v) {
    TrainingSelection s;
    s.has_at = true;
    s.at = {u, v};
    return s;
}

// A real cut-out laid on a real background: `patch` (grey) blended through `alpha` (0..1) after
// the similarity transform (angle, scale about the patch centre, then its centre moved to uv).
void lay(cv::Mat& image, const cv::Mat& patch, const cv::Mat& alpha, cv::Point2d uv,
         double angle_deg, double scale) {
    const cv::Point2f c(static_cast<float>(patch.cols - 1) / 2,
                        static_cast<float>(patch.rows - 1) / 2);
    cv::Mat M = cv::getRotationMatrix2D(c, -angle_deg, scale);
    M.at<double>(0, 2) += uv.x - c.x;
    M.at<double>(1, 2) += uv.y - c.y;
    cv::Mat p, a;
    cv::warpAffine(patch, p, M, image.size(), cv::INTER_CUBIC, cv::BORDER_CONSTANT, 0);
    cv::warpAffine(alpha, a, M, image.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
    cv::Mat f, pf;
    image.convertTo(f, CV_32F);
    p.convertTo(pf, CV_32F);
    f = f.mul(1 - a) + pf.mul(a);
    f.convertTo(image, CV_8U);
}

// Where the laid patch's point q (patch pixels) lands.
cv::Point2d landing(const cv::Mat& patch, cv::Point2d q, cv::Point2d uv, double angle_deg,
                    double scale) {
    const double cx = (patch.cols - 1) / 2.0, cy = (patch.rows - 1) / 2.0;
    const double a = angle_deg * CV_PI / 180, c = std::cos(a), s = std::sin(a);
    const double x = q.x - cx, y = q.y - cy;
    return {uv.x + scale * (c * x - s * y), uv.y + scale * (s * x + c * y)};
}

struct Laid {
    cv::Point2d uv;
    double angle_deg, scale;
};

// A tilted camera's view of an image of `size`: the top edge narrower by `share` of the width on
// each side, the bottom edge as it is (source pixel -> tilted pixel).
cv::Matx33d keystoneOf(cv::Size size, double share) {
    const float w = static_cast<float>(size.width), h = static_cast<float>(size.height);
    const float d = static_cast<float>(share) * w;
    const cv::Point2f from[4] = {{0, 0}, {w, 0}, {w, h}, {0, h}};
    const cv::Point2f to[4] = {{d, 0}, {w - d, 0}, {w, h}, {0, h}};
    return cv::getPerspectiveTransform(from, to);
}

struct SweetMatch {
    int whole = 0, whole_found = 0;  // sweets of the truth not cut by the border
    int false_reports = 0;           // reports near no sweet of the truth, whole or cut
    double worst_px = 0;             // of the whole sweets found
    int within_half_px = 0;          // of the whole sweets found, those within 0.5 px
};

// Reports on smarties.png seen through the homography H (identity: the photograph as it is)
// against the colour circle fits of photos/smarties.json, mapped by H.
SweetMatch matchSweets(const std::vector<Instance>& found, const cv::Matx33d& H) {
    std::ifstream f(VISGUIDE_SOURCE_DIR "/tests/core/vision/photos/smarties.json");
    const nlohmann::json truth = nlohmann::json::parse(f);
    SweetMatch m;
    std::vector<bool> used(found.size(), false);
    for (const auto& p : truth["parts"]) {
        const cv::Vec3d q = H * cv::Vec3d(p["u"].get<double>(), p["v"].get<double>(), 1);
        const double u = q[0] / q[2], v = q[1] / q[2];
        int best = -1;
        double best_d = 6;
        for (size_t i = 0; i < found.size(); ++i) {
            const double d = std::hypot(found[i].u - u, found[i].v - v);
            if (d < best_d) {
                best_d = d;
                best = static_cast<int>(i);
            }
        }
        if (best >= 0) used[static_cast<size_t>(best)] = true;
        if (p["cut_by_border"]) continue;
        ++m.whole;
        if (best < 0) {
            qWarning("sweet at (%.1f, %.1f) not found", u, v);
            continue;
        }
        ++m.whole_found;
        m.worst_px = std::max(m.worst_px, best_d);
        m.within_half_px += best_d <= 0.5 ? 1 : 0;
    }
    for (bool u : used) m.false_reports += u ? 0 : 1;
    return m;
}

// A backlit photograph of six identical dark blades on a light table (opencv-doc's
// pca_test1.jpg), the table's dark frame and the room in view: the table is the region of
// interest, and a finder holds the blade trained at (430, 240).
struct LightTable {
    nlohmann::json truth;
    cv::Mat image, roi;
    ObjectFinder finder;
    double trained_length = 0;  // px, of the trained blade (blob analysis)
};

// `with_roi`: the table is the truth's region of interest, else found by itself (BeltRegion).
LightTable lightTable(bool with_roi = true) {
    LightTable t;
    std::ifstream f(VISGUIDE_SOURCE_DIR "/tests/core/vision/photos/light_table.json");
    t.truth = nlohmann::json::parse(f);
    t.image = readGrey(t.truth["image"].get<std::string>());
    if (t.image.empty()) return t;
    const auto& r = t.truth["roi"];
    t.roi = cv::Mat::zeros(t.image.size(), CV_8U);
    t.roi(cv::Rect(r[0], r[1], r[2], r[3])) = 255;
    TrainingSelection selection = at(430, 240);
    if (with_roi) selection.roi = t.roi;
    t.finder.addModel(ShapeModel::train("BLADE", t.image, Segmenter(), selection));
    for (const auto& p : t.truth["parts"])
        if (std::hypot(p["u"].get<double>() - 430, p["v"].get<double>() - 240) < 20)
            t.trained_length = p["length_px"].get<double>();
    return t;
}

struct BladeMatch {
    int matched = 0;           // blades of the truth with a report within 10 px
    int beyond_allowance = 0;  // of those reports, farther from the blade than it allows
    double worst_px = 0, worst_deg = 0, lowest_score = 1;
};

// The reports of `found` against the blob analysis of the truth file.
// The photograph seen through H (identity: as it is), whose change of the blades' lengths
// widens the allowance by `length_change` (a share) of half a blade.
BladeMatch matchBlades(const LightTable& table, const FindResult& found,
                       const cv::Matx33d& H = cv::Matx33d::eye(), double length_change = 0) {
    BladeMatch m;
    for (const auto& p : table.truth["parts"]) {
        // A blade shorter or longer than the trained one is fitted on the shape they share (the
        // waist, an end): its centroid lies up to half the difference in length from where the
        // trained blade's frame origin lands (the upright blade, 3.6% shorter: 5.1 px; its
        // silhouette matches the trained one's best, IoU 0.944 against 0.940, aligned that way).
        const double length = p["length_px"].get<double>();
        const double allowed =
            2.5 + 0.5 * std::abs(length - table.trained_length) + 0.5 * length_change * length;
        const cv::Vec3d q = H * cv::Vec3d(p["u"].get<double>(), p["v"].get<double>(), 1);
        for (const Instance& in : found.instances) {
            const double d = std::hypot(in.u - q[0] / q[2], in.v - q[1] / q[2]);
            if (d > 10) continue;
            ++m.matched;
            if (d >= allowed) {
                qWarning("a blade %.2f px off, %.2f allowed", d, allowed);
                ++m.beyond_allowance;
            }
            m.worst_px = std::max(m.worst_px, d);
            const double turn = std::remainder(in.angle_deg - p["angle_deg"].get<double>(), 180.0);
            m.worst_deg = std::max(m.worst_deg, std::abs(turn));
            m.lowest_score = std::min(m.lowest_score, in.score);
        }
    }
    return m;
}

}  // namespace

class RealPhotoTest : public QObject {
    Q_OBJECT

  private slots:
    void initTestCase() {
        if (readGrey(std::string(kOpencvData) + "smarties.png").empty() ||
            readGrey(std::string(kSkimageData) + "coins.png").empty())
            QSKIP(
                "the photographs of opencv-doc and python3-skimage are not installed "
                "(resources/bootstrap.sh installs them)");
    }

    // Every coin of the coins photograph (24 different coins on a dark cloth, front-lit, with
    // relief) is found in its own training image at the pose it was trained at: a class's
    // model never depends on the background around it.
    void train_eachRealCoin_foundInItsOwnTrainingImage() {
        const cv::Mat image = readGrey(std::string(kSkimageData) + "coins.png");
        // Hand-measured centres (pixels), row by row.
        const double coins[][2] = {{44, 56},   {101, 57},  {156, 53},  {216, 53},  {276, 54},
                                   {335, 46},  {45, 125},  {102, 126}, {154, 127}, {205, 124},
                                   {271, 120}, {336, 125}, {44, 197},  {102, 196}, {154, 198},
                                   {212, 193}, {274, 194}, {347, 186}, {46, 258},  {114, 265},
                                   {172, 259}, {245, 262}, {302, 261}, {358, 267}};
        int found = 0;
        for (const auto& c : coins) {
            const ShapeModel m = ShapeModel::train("COIN", image, Segmenter(), at(c[0], c[1]));
            ObjectFinder finder;
            finder.addModel(m);
            bool here = false;
            for (const Instance& in : finder.find(image).instances)
                here = here ||
                       std::hypot(in.u - m.trainedOrigin().x, in.v - m.trainedOrigin().y) < 0.5;
            if (!here) qWarning("coin at (%.0f, %.0f) not found in its own image", c[0], c[1]);
            found += here ? 1 : 0;
        }
        QCOMPARE(found, 24);
    }

    // The smarties photograph: touching sweets of six colours, front-lit, with soft shadows
    // and a specular highlight on each. Trained on one green sweet, the sweets of the other
    // colours are found where the colour-based circle fits of photos/smarties.json put them
    // (their grey contrast differs from the trained one's by up to 2.5x), and nothing else.
    void find_smarties_wholeSweetsFoundNoneFalse() {
        const cv::Mat image = readGrey(std::string(kOpencvData) + "smarties.png");
        ObjectFinder finder;
        finder.addModel(ShapeModel::train("SWEET", image, Segmenter(), at(268, 117)));
        const SweetMatch m = matchSweets(finder.find(image).instances, cv::Matx33d::eye());
        qInfo(
            "smarties: %d of %d whole sweets found, %d false, %d within 0.5 px, worst position "
            "%.2f px (the truth is the colour outline; the grey silhouette includes the soft "
            "shadow)",
            m.whole_found, m.whole, m.false_reports, m.within_half_px, m.worst_px);
        QCOMPARE(m.false_reports, 0);
        // 8 of 10 before the stretch: a brown sweet touching a red one, and a red one whose
        // shadow doubles its outline on one side, scored 0.62-0.64 against 0.65 as similarities.
        // Positions were up to 1.8 px off the colour outline, towards the shadow, before the
        // sweet (its outline nearly a circle) was reported at its outline's centre (README).
        QCOMPARE(m.whole_found, m.whole);
        QVERIFY2(m.worst_px < 1.5, qPrintable(QString::number(m.worst_px)));
        QVERIFY2(m.within_half_px >= 7, qPrintable(QString::number(m.within_half_px)));
    }

    // The smarties photographed by a tilted camera (a keystone: the top of the view 5% or 10%
    // narrower on each side than the bottom, so the sweets look up to 20% narrower than tall
    // there): trained on the photograph as it is, every whole sweet is found in the tilted view.
    // As similarities 5 and 1 of the 10; the anisotropic stretch of the full-resolution fit
    // takes the perspective up (RefineSettings::max_stretch).
    void find_smartiesThroughATiltedCamera_everyWholeSweet_data() {
        QTest::addColumn<double>("keystone");
        QTest::newRow("5% each side") << 0.05;
        QTest::newRow("10% each side") << 0.10;
    }
    void find_smartiesThroughATiltedCamera_everyWholeSweet() {
        QFETCH(double, keystone);
        const cv::Mat image = readGrey(std::string(kOpencvData) + "smarties.png");
        ObjectFinder finder;
        finder.addModel(ShapeModel::train("SWEET", image, Segmenter(), at(268, 117)));
        const cv::Matx33d H = keystoneOf(image.size(), keystone);
        cv::Mat tilted;
        cv::warpPerspective(image, tilted, H, image.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
        const SweetMatch m = matchSweets(finder.find(tilted).instances, H);
        qInfo("%d of %d whole sweets found, %d false, worst %.2f px", m.whole_found, m.whole,
              m.false_reports, m.worst_px);
        QCOMPARE(m.false_reports, 0);
        QCOMPARE(m.whole_found, m.whole);
        QVERIFY(m.worst_px < 3.0);
    }

    // The same tilted views through a calibration that rectifies (calibrate --rectify): its
    // plane map is the keystone's inverse at 0.2 mm per photograph pixel, the sweet is trained
    // in the rectified view as `train --at` takes it, and every whole sweet is found, none
    // false, within the bound of the photograph as it is (its worst, 1.80 px against the circle
    // fits, is the soft shadows' bias, which dominates here: 2.37 / 1.97 px rectified, 2.65 /
    // 2.04 px as seen; tests/core/calib/RectifiedViewTest has the exact truth).
    void find_smartiesThroughATiltedCameraRectified_everyWholeSweet_data() {
        QTest::addColumn<double>("keystone");
        QTest::newRow("5% each side") << 0.05;
        QTest::newRow("10% each side") << 0.10;
    }
    void find_smartiesThroughATiltedCameraRectified_everyWholeSweet() {
        QFETCH(double, keystone);
        const cv::Mat image = readGrey(std::string(kOpencvData) + "smarties.png");
        const cv::Matx33d H = keystoneOf(image.size(), keystone);
        cv::Mat tilted;
        cv::warpPerspective(image, tilted, H, image.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
        Calibration calib;
        calib.model = CalibrationModel::Homography;
        Eigen::Matrix3d H_photo_tilted;
        cv::cv2eigen(cv::Mat(H.inv()), H_photo_tilted);
        calib.H_base_px = Eigen::Vector3d(0.2, 0.2, 1).asDiagonal() * H_photo_tilted;
        calib.H_base_px /= calib.H_base_px(2, 2);
        calib.image_width = image.cols;
        calib.image_height = image.rows;
        calib.rectify = true;
        // What the camera saw of the photograph (the rest of the tilted image is made up by the
        // warp's border rule): the region of interest, in the camera image's pixels.
        std::vector<cv::Point2d> seen;
        for (const cv::Point2d& c :
             {cv::Point2d(1, 1), cv::Point2d(image.cols - 2, 1),
              cv::Point2d(image.cols - 2, image.rows - 2), cv::Point2d(1, image.rows - 2)}) {
            const cv::Vec3d q = H * cv::Vec3d(c.x, c.y, 1);
            seen.emplace_back(q[0] / q[2], q[1] / q[2]);
        }
        calib.roi = RegionOfInterest(seen);
        const CalibratedImages images(calib);
        const cv::Mat view = images(tilted);
        const cv::Vec3d at_tilted = H * cv::Vec3d(268, 117, 1);
        const Eigen::Vector2d at_view =
            images.toView({at_tilted[0] / at_tilted[2], at_tilted[1] / at_tilted[2]});
        ObjectFinder finder;
        finder.addModel(
            ShapeModel::train("SWEET", view, Segmenter(), at(at_view.x(), at_view.y())));
        std::vector<Instance> found = finder.find(view, images.roiMask(view.size())).instances;
        // Through the camera image's pixels (as locate reports them) into the photograph's,
        // where the truth was measured.
        const cv::Matx33d H_photo = H.inv();
        for (Instance& in : found) {
            const Eigen::Vector2d uv = images.toSource({in.u, in.v});
            const cv::Vec3d q = H_photo * cv::Vec3d(uv.x(), uv.y(), 1);
            in.u = q[0] / q[2];
            in.v = q[1] / q[2];
        }
        const SweetMatch m = matchSweets(found, cv::Matx33d::eye());
        qInfo("rectified: %d of %d whole sweets found, %d false, worst %.2f px", m.whole_found,
              m.whole, m.false_reports, m.worst_px);
        QCOMPARE(m.false_reports, 0);
        QCOMPARE(m.whole_found, m.whole);
        QVERIFY(m.worst_px < 3.0);
    }

    // A backlit photograph of six identical dark blades on a light table (opencv-doc's
    // pca_test1.jpg), the table's dark frame and the room in view: the table is the region of
    // interest. Trained on one blade, every blade is found where the blob analysis of
    // photos/light_table.json puts it. The backlight is brighter at the top, where the blades
    // look thinner (their areas differ by 16%, their lengths by 5%): the outline offset of the
    // refinement takes it up (the upright blade scored 0.66 against 0.65 without it, 0.72 with).
    // The blade's silhouette is 2-fold symmetric to ShapeModel's test but its ends differ: each
    // blade is fitted both ways round (nearSymmetricTurns) and fits one of them best (0.72 ->
    // 0.81 for the upright blade, the trained blade 0.86 -> 1.0 in its own image).
    void find_lightTable_everyBladeInsideTheRoi() {
        const LightTable table = lightTable();
        if (table.image.empty()) QSKIP("opencv-doc's pca_test1.jpg is not installed");
        const FindResult found = table.finder.find(table.image, table.roi);
        const BladeMatch m = matchBlades(table, found);
        qInfo(
            "light table: %d of %zu blades found, %zu reports, worst %.2f px and %.2f deg off the "
            "blob analysis, lowest score %.3f",
            m.matched, table.truth["parts"].size(), found.instances.size(), m.worst_px, m.worst_deg,
            m.lowest_score);
        QCOMPARE(m.matched, int(table.truth["parts"].size()));
        QCOMPARE(found.instances.size(), table.truth["parts"].size());
        QCOMPARE(m.beyond_allowance, 0);
        QVERIFY(m.worst_deg < 0.5);
        // 0.661 without the outline offset, 0.716 without the turns.
        QVERIFY2(m.lowest_score >= 0.78, "a blade found only just above the threshold");
    }

    // With no region of interest the finder looks for the table itself (the one rule,
    // beltRegionOr); told that the caller has looked already (EmptyRegion::WholeImage, as
    // PickPlanner does after segmenting), it searches the whole view as given, the dark frame
    // and the room included, and the blades are not all found.
    void find_lightTableNoRegion_tableFoundUnlessToldTheWholeImage() {
        const LightTable table = lightTable();
        if (table.image.empty()) QSKIP("opencv-doc's pca_test1.jpg is not installed");
        const BladeMatch byItself = matchBlades(table, table.finder.find(table.image, cv::Mat()));
        const BladeMatch whole = matchBlades(
            table,
            table.finder.find(table.image, cv::Mat(), ObjectFinder::EmptyRegion::WholeImage));
        qInfo("table found by itself: %d blades; the whole image: %d", byItself.matched,
              whole.matched);
        QCOMPARE(byItself.matched, int(table.truth["parts"].size()));
        QVERIFY(whole.matched < byItself.matched);
    }

    // The light table photographed out of focus or while moving: trained on the sharp photograph,
    // every blade is still found in the blurred one. The edge thresholds follow the parts' blurred
    // edges down (vision/EdgeSharpness); at their shares of the contrast the 11 px blurs across
    // the blades erased their long sides (1 of 6 found with the vertical blur, 5 of 6 with the
    // others).
    void find_blurredLightTable_everyBladeFound_data() {
        QTest::addColumn<double>("sigma");
        QTest::addColumn<int>("motion_w");
        QTest::addColumn<int>("motion_h");
        QTest::addColumn<bool>("table_found_by_itself");  // else the truth's region of interest
        QTest::newRow("defocus, sigma 3 px") << 3.0 << 1 << 1 << false;
        QTest::newRow("motion 11 px across the blades") << 0.0 << 1 << 11 << false;
        QTest::newRow("motion 11 px along them") << 0.0 << 11 << 1 << false;
        // Along the five lying blades and across the upright one, whose few blurred edges a
        // quartile over both directions outvoted (5 of 6; the truth's rectangle, which takes in
        // the blurred frame, hid that).
        QTest::newRow("motion 11 px along them, no region") << 0.0 << 11 << 1 << true;
    }
    void find_blurredLightTable_everyBladeFound() {
        QFETCH(double, sigma);
        QFETCH(int, motion_w);
        QFETCH(int, motion_h);
        QFETCH(bool, table_found_by_itself);
        const LightTable table = lightTable(!table_found_by_itself);
        if (table.image.empty()) QSKIP("opencv-doc's pca_test1.jpg is not installed");
        cv::Mat blurred;
        if (sigma > 0)
            cv::GaussianBlur(table.image, blurred, {0, 0}, sigma);
        else
            cv::blur(table.image, blurred, {motion_w, motion_h});
        const FindResult found =
            table.finder.find(blurred, table_found_by_itself ? cv::Mat() : table.roi);
        const BladeMatch m = matchBlades(table, found);
        qInfo("%d of %zu blades found, %zu reports, worst %.2f px off, lowest score %.3f",
              m.matched, table.truth["parts"].size(), found.instances.size(), m.worst_px,
              m.lowest_score);
        QCOMPARE(m.matched, int(table.truth["parts"].size()));
        QCOMPARE(found.instances.size(), table.truth["parts"].size());
        QCOMPARE(m.beyond_allowance, 0);
        QVERIFY(m.worst_deg < 1.0);
    }

    // The light table through a tilted camera (a keystone: the top of the view 5% narrower on
    // each side): every blade found. Tracked as similarities, the lowest blade's ends lay beyond
    // the 3 px the fit looks for edges; the stretch refit looks 8 px (0.63 -> 0.82; 5 of 6
    // before).
    void find_lightTableThroughATiltedCamera_everyBladeFound() {
        const LightTable table = lightTable();
        if (table.image.empty()) QSKIP("opencv-doc's pca_test1.jpg is not installed");
        const cv::Matx33d H = keystoneOf(table.image.size(), 0.05);
        cv::Mat tilted, roi;
        cv::warpPerspective(table.image, tilted, H, table.image.size(), cv::INTER_LINEAR,
                            cv::BORDER_REPLICATE);
        cv::warpPerspective(table.roi, roi, H, table.image.size(), cv::INTER_NEAREST);
        const FindResult found = table.finder.find(tilted, roi);
        const BladeMatch m = matchBlades(table, found, H, 0.10);
        qInfo("%d of %zu blades found, %zu reports, worst %.2f px, lowest score %.3f", m.matched,
              table.truth["parts"].size(), found.instances.size(), m.worst_px, m.lowest_score);
        QCOMPARE(m.matched, int(table.truth["parts"].size()));
        QCOMPARE(found.instances.size(), table.truth["parts"].size());
        QCOMPARE(m.beyond_allowance, 0);
    }

    // Real cut-outs (the dark jar lid and the coin of opencv-doc's stuff.jpg, photographed on a
    // wooden desk) laid at known poses, sizes (+-8%) and turns on the desk's own wood, then
    // JPEG-compressed: every one found, within 0.5 px of where it was laid.
    void find_composedRealCutouts_withinHalfPixelOfTheLaidPose_data() {
        QTest::addColumn<int>("x");
        QTest::addColumn<int>("y");
        QTest::addColumn<int>("size");
        // Two of the four copies of another colour: their grey mirrored about the desk's, so
        // they stand out of it the other way (the trained copy keeps its own).
        QTest::addColumn<bool>("other_colour");
        QTest::newRow("jar lid") << 188 << 17 << 80 << false;
        QTest::newRow("coin") << 183 << 282 << 52 << false;
        QTest::newRow("jar lid, two of another colour") << 188 << 17 << 80 << true;
        QTest::newRow("coin, two of another colour") << 183 << 282 << 52 << true;
    }
    void find_composedRealCutouts_withinHalfPixelOfTheLaidPose() {
        QFETCH(int, x);
        QFETCH(int, y);
        QFETCH(int, size);
        QFETCH(bool, other_colour);
        const cv::Mat stuff = readGrey(std::string(kOpencvData) + "stuff.jpg");
        QVERIFY(!stuff.empty());
        const cv::Mat patch = stuff(cv::Rect(x, y, size, size)).clone();
        // The cut-out's alpha: its difference from the desk around it, soft over 12 grey levels.
        const double desk = cv::mean(stuff(cv::Rect(x, y + size, size, 6)))[0];
        cv::Mat alpha;
        cv::absdiff(patch, cv::Scalar(desk), alpha);
        alpha.convertTo(alpha, CV_32F, 1.0 / 12, -1.0);
        alpha = cv::min(cv::max(alpha, 0.0), 1.0);
        cv::Mat solid = alpha > 0.5;
        cv::morphologyEx(solid, solid, cv::MORPH_CLOSE,
                         cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7}));
        cv::Mat solidF;
        solid.convertTo(solidF, CV_32F, 1.0 / 255);
        alpha = cv::max(alpha, solidF);
        cv::GaussianBlur(alpha, alpha, {3, 3}, 0.7);

        // The desk: the empty wood at the right of the photograph, twice its size.
        cv::Mat scene;
        cv::resize(stuff(cv::Rect(420, 250, 220, 230)), scene, {440, 460}, 0, 0, cv::INTER_CUBIC);
        const std::vector<Laid> laid = {{{110, 110}, 0, 1.0},
                                        {{330, 105}, 37, 0.95},
                                        {{105, 340}, 125, 1.08},
                                        {{320, 330}, 250, 0.93}};
        // Mirrored about the desk around the part (the median of the cut-out's border), so
        // that the desk laid with it stays the desk's grey.
        std::vector<uchar> border;
        for (int i = 0; i < size; ++i)
            for (uchar v : {patch.at<uchar>(0, i), patch.at<uchar>(size - 1, i),
                            patch.at<uchar>(i, 0), patch.at<uchar>(i, size - 1)})
                border.push_back(v);
        std::nth_element(border.begin(), border.begin() + border.size() / 2, border.end());
        cv::Mat mirrored;
        patch.convertTo(mirrored, CV_8U, -1.0, 2.0 * border[border.size() / 2]);
        for (size_t i = 0; i < laid.size(); ++i) {
            const Laid& l = laid[i];
            lay(scene, other_colour && i % 2 ? mirrored : patch, alpha, l.uv, l.angle_deg, l.scale);
        }
        std::vector<uchar> jpeg;
        cv::imencode(".jpg", scene, jpeg, {cv::IMWRITE_JPEG_QUALITY, 85});
        scene = cv::imdecode(jpeg, cv::IMREAD_GRAYSCALE);

        const ShapeModel m = ShapeModel::train("CUTOUT", scene, Segmenter(), at(110, 110));
        // The model frame, back in the patch's pixels, lands on each laid copy.
        const cv::Point2d q(m.trainedOrigin().x - 110 + (patch.cols - 1) / 2.0,
                            m.trainedOrigin().y - 110 + (patch.rows - 1) / 2.0);
        ObjectFinder finder;
        finder.addModel(m);
        const FindResult r = finder.find(scene);
        QCOMPARE(static_cast<int>(r.instances.size()), static_cast<int>(laid.size()));
        double worst = 0;
        for (const Laid& l : laid) {
            const cv::Point2d t = landing(patch, q, l.uv, l.angle_deg, l.scale);
            double best = 1e9;
            for (const Instance& in : r.instances)
                best = std::min(best, std::hypot(in.u - t.x, in.v - t.y));
            worst = std::max(worst, best);
            QVERIFY2(best < 0.5, qPrintable(QString("laid at (%1, %2): nearest found %3 px off")
                                                .arg(t.x)
                                                .arg(t.y)
                                                .arg(best)));
        }
        qInfo("worst position error %.3f px over %zu laid copies", worst, laid.size());
    }
};

QTEST_GUILESS_MAIN(RealPhotoTest)
#include "RealPhotoTest.moc"

// Tests of core/vision on scenes drawn by hand and rendered by SceneRenderer.
#include <QtTest/QtTest>
#include <cmath>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "VisionScenes.h"
#include "scene/ShapeBuilder.h"
#include "vision/BlobAnalyzer.h"
#include "vision/CandidateArbiter.h"
#include "vision/EdgeExtractor.h"
#include "vision/ModelFootprint.h"
#include "vision/ObjectFinder.h"
#include "vision/Segmenter.h"
#include "vision/ShapeModel.h"

using namespace visguide;
using namespace visguide::vistest;

namespace {

RenderSettings lit(double gain = 1.0, double gradient = 0.3, bool dark_parts = true) {
    RenderSettings s = dark_parts ? RenderSettings::darkOnBright() : RenderSettings::brightOnDark();
    s.gain = gain;
    s.gradient = gradient;
    s.gradient_deg = 35;
    s.noise_sigma = 2.0;
    s.blur_sigma_px = 0.6;
    return s;
}

double wrapDiff(double a, double b, double modulus) {
    double d = std::fmod(a - b, modulus);
    if (d > modulus / 2) d -= modulus;
    if (d < -modulus / 2) d += modulus;
    return d;
}

// Trained once per camera scale for all find tests: the four classes and where each one's model
// frame lies on the part (mm, part frame, from the training scene's truth).
struct Trained {
    CameraModel cam;
    ObjectFinder finder;
    std::map<std::string, ModelInPart> model_on_part;
    std::map<std::string, ShapeModel> models;
};

// The sample cell's camera and light (samples/cell/cell.json).
CameraModel cellCamera() { return CameraModel::downLooking(450, 0, 0, 800, 0.25, 0, 1280, 1024); }
RenderSettings cellLight() {
    RenderSettings s = RenderSettings::darkOnBright();
    s.gradient = 0.1;
    s.gradient_deg = 30;
    s.noise_sigma = 1.0;
    s.blur_sigma_px = 0.6;
    s.texture_grey = 1.5;
    return s;
}

// rig: "test" (sceneCamera, 0.2 mm/px at 600 mm, lit()) or "cell" (cellCamera, cellLight()).
Trained& trained(const std::string& rig = "test") {
    static std::map<std::string, Trained> cache;
    auto it = cache.find(rig);
    if (it != cache.end()) return it->second;
    Trained out;
    const bool cell = rig == "cell";
    out.cam = cell ? cellCamera() : sceneCamera();
    SceneMaker maker(out.cam);
    for (const auto& name : samplePartNames()) {
        const Scene training = maker.single(name, 23);
        const RenderResult rr =
            SceneRenderer(out.cam, cell ? cellLight() : lit()).renderWithTruth(training);
        ShapeModel m = ShapeModel::train(name, rr.image);
        out.finder.addModel(m);
        out.model_on_part[name] =
            modelInPart(out.cam, training, training.parts[0], m.trainedOrigin().x,
                        m.trainedOrigin().y, m.trainedAngleDeg());
        out.models.emplace(name, m);
    }
    return cache.emplace(rig, std::move(out)).first->second;
}

struct Score {
    int truths = 0, hits = 0, detections = 0, wrong = 0, distractor_reports = 0;
    double se_pos = 0, se_ang = 0;
    int n = 0;
    std::vector<std::string> misses;
};

void evaluate(const Scene& scene, const RenderResult& rr, const std::vector<PlacedTruth>& placed,
              const FindResult& fr, Score& sc) {
    Trained& T = trained();
    std::vector<bool> used(fr.instances.size(), false);
    for (const auto& p : placed) {
        const PartTruth* t = nullptr;
        for (const auto& pt : rr.parts)
            if (pt.id == p.id) t = &pt;
        if (!t || !t->in_view || !p.is_class) continue;
        const Frame2 E =
            modelFrameInImage(T.cam, scene, *scene.find(p.id), T.model_on_part.at(p.name), p.size);
        ++sc.truths;
        int best = -1;
        double bestD = 1e9;
        for (size_t i = 0; i < fr.instances.size(); ++i) {
            const auto& in = fr.instances[i];
            const double d = std::hypot(in.u - E.u, in.v - E.v);
            if (!used[i] && in.model == p.name && d < bestD) {
                bestD = d;
                best = static_cast<int>(i);
            }
        }
        if (best < 0 || bestD > 10) {
            sc.misses.push_back(
                p.name + " at (" + std::to_string(E.u) + ", " + std::to_string(E.v) + ")" +
                (p.covered ? " (covered)" : "") + (p.partly_out ? " (partly out)" : "") +
                (scene.find(p.id)->base_height_mm > 0 ? " (lying on another)" : ""));
            continue;
        }
        used[static_cast<size_t>(best)] = true;
        ++sc.hits;
        if (!p.covered && !p.partly_out) {
            const auto& in = fr.instances[static_cast<size_t>(best)];
            sc.se_pos += bestD * bestD;
            const double da = wrapDiff(in.angle_deg, E.deg, T.models.at(p.name).angleModulusDeg());
            sc.se_ang += da * da;
            ++sc.n;
        }
    }
    sc.detections += static_cast<int>(fr.instances.size());
    for (size_t i = 0; i < used.size(); ++i) {
        if (used[i]) continue;
        ++sc.wrong;
        const auto& in = fr.instances[i];
        qWarning("wrong: %s at (%.1f, %.1f) score %.2f", in.model.c_str(), in.u, in.v, in.score);
        for (const auto& p : placed)
            for (const auto& pt : rr.parts)
                if (pt.id == p.id && !p.is_class &&
                    std::hypot(pt.uv_C.x() - in.u, pt.uv_C.y() - in.v) < 60)
                    ++sc.distractor_reports;
    }
}

}  // namespace

class VisionTest : public QObject {
    Q_OBJECT
  private slots:
    void segmentation_lightingAndPolarity_maskHoldsEveryCoveredPixel_data();
    void segmentation_lightingAndPolarity_maskHoldsEveryCoveredPixel();
    void blob_rectangleWithHole_matchesHandComputedMoments();
    void blob_locateBlob_hasNullOrientation();
    void model_asymmetricPart_sameFrameAtAnyTrainingRotation();
    void model_symmetry_detected_data();
    void model_symmetry_detected();
    void model_json_roundTripFindsTheSame();
    void edge_saturatedBrightSide_foundAtTheMidLevel();
    void find_touchingScenes_targetsMet();
    void find_harderScenes_targetsMet();
    void find_distractorsAndTexture_giveNoInstance();
    void find_partsOfOtherColours_allFoundAsAccurately_data();
    void find_partsOfOtherColours_allFoundAsAccurately();
    void find_coveredAndPartlyOutOfView_found();
    void find_glareOpenToAClippedBelt_partFoundShorterStripNot_data();
    void find_glareOpenToAClippedBelt_partFoundShorterStripNot();
    void truth_modelFrameOfRaisedOrResizedPart_isWhereTheRendererDrawsIt();
    void arbiter_teAcrossCoinAndLaInItsNotch_isSuppressed_regression3();
    void find_laInCoinNotch_bothFound_regression3_data();
    void find_laInCoinNotch_bothFound_regression3();
    void badInput_clearErrors();
};

void VisionTest::segmentation_lightingAndPolarity_maskHoldsEveryCoveredPixel_data() {
    QTest::addColumn<double>("gain");
    QTest::addColumn<double>("gradient");
    QTest::addColumn<bool>("dark");
    QTest::newRow("dark parts, gain 0.5, +/-30%") << 0.5 << 0.3 << true;
    QTest::newRow("dark parts, gain 1.5, +/-30%") << 1.5 << 0.3 << true;
    QTest::newRow("bright parts, gain 0.5, +/-30%") << 0.5 << 0.3 << false;
    QTest::newRow("bright parts, gain 1.2, -30% radial") << 1.2 << 0.3 << false;
}

void VisionTest::segmentation_lightingAndPolarity_maskHoldsEveryCoveredPixel() {
    QFETCH(double, gain);
    QFETCH(double, gradient);
    QFETCH(bool, dark);
    const CameraModel cam = sceneCamera(640, 512, 0.4);
    SceneMaker maker(cam);
    std::mt19937 rng(5);
    std::vector<PlacedTruth> placed;
    SceneSpec spec;
    spec.min_parts = 6;
    spec.max_parts = 8;
    const Scene scene = maker.make(rng, spec, placed);
    RenderSettings rs = lit(gain, gradient, dark);
    // A belt of 150 keeps gain 1.5 with +30% light below saturation: where the sensor clips,
    // no threshold can tell a half-covered pixel from the belt.
    if (dark) rs.belt_grey = 150;
    if (QString(QTest::currentDataTag()).contains("radial"))
        rs.gradient_shape = RenderSettings::Gradient::Radial;
    const RenderResult rr = SceneRenderer(cam, rs).renderWithTruth(scene);
    const Segmentation seg = Segmenter().segment(rr.image);
    QCOMPARE(seg.polarity, dark ? -1 : 1);
    cv::Mat halfCovered = rr.coverage >= 0.5, clearBelt;
    cv::dilate(rr.coverage > 0, clearBelt, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
    clearBelt = ~clearBelt;
    const int covered = cv::countNonZero(halfCovered);
    const int leaks = cv::countNonZero(halfCovered & ~seg.mask);
    const int belt = cv::countNonZero(clearBelt);
    const int falseFg = cv::countNonZero(clearBelt & seg.mask);
    QVERIFY2(
        leaks == 0,
        qPrintable(QString("%1 of %2 half-covered pixels read as belt").arg(leaks).arg(covered)));
    QVERIFY2(falseFg < belt / 10000,
             qPrintable(QString("%1 belt pixels read as part").arg(falseFg)));
    // The flattened image is ~0 on the belt whatever the gradient.
    const cv::Scalar beltMean = cv::mean(seg.normalized, clearBelt);
    QVERIFY(std::abs(beltMean[0]) < 0.02);
}

void VisionTest::blob_rectangleWithHole_matchesHandComputedMoments() {
    // A 24 x 8 mm plate with a 4 x 2 mm hole 8 mm right of its centre, at 0.2 mm/px: 120 x 40 px
    // minus 20 x 10 px, area 4600 px^2, C 200 * 40 / 4600 px from the plate centre away from the
    // hole, MIA along the plate, 1 hole, perimeter 320 px.
    for (double deg : {0.0, 30.0}) {
        auto shape = std::make_shared<PartShape>();
        shape->name = "RECT";
        shape->outline = {{-12, -4}, {12, -4}, {12, 4}, {-12, 4}};
        shape->holes = {{{6, -1}, {6, 1}, {10, 1}, {10, -1}}};
        const CameraModel cam = sceneCamera(320, 256, 0.2);
        Scene scene;
        const Eigen::Vector3d xy = cam.backProject({160.3, 128.6}, 0);
        scene.addPart(shape, {xy.x(), xy.y(), deg});
        RenderSettings rs = lit(1.0, 0.3);
        rs.noise_sigma = 0.5;
        const RenderResult rr = SceneRenderer(cam, rs).renderWithTruth(scene);
        BlobAnalyzer ba;
        const auto blobs = ba.analyze(Segmenter().segment(rr.image));
        QCOMPARE(static_cast<int>(blobs.size()), 1);
        const Blob& b = blobs[0];
        const PartTruth& t = rr.parts[0];
        // The top face is 3.5 mm nearer the camera than the table: magnified by k.
        const double k = 0.2 / cam.mmPerPixelAt(shape->thickness_mm);
        const double a = t.x_axis_deg * M_PI / 180, off = -200.0 * 40 / 4600 * k;
        const double cx = t.uv_origin.x() + off * std::cos(a),
                     cy = t.uv_origin.y() + off * std::sin(a);
        QVERIFY2(std::abs(b.area - 4600 * k * k) < 4600 * 0.003,
                 qPrintable(QString::number(b.area)));
        QVERIFY2(
            std::hypot(b.uv_C.x - cx, b.uv_C.y - cy) < 0.02,
            qPrintable(
                QString("C (%1, %2) vs (%3, %4)").arg(b.uv_C.x).arg(b.uv_C.y).arg(cx).arg(cy)));
        double dm = std::fmod(b.mia_deg - t.x_axis_deg + 720, 180.0);
        if (dm > 90) dm -= 180;
        QVERIFY2(std::abs(dm) < 0.05,
                 qPrintable(QString("MIA %1 vs %2").arg(b.mia_deg).arg(t.x_axis_deg)));
        QCOMPARE(b.holes, 1);
        if (deg == 0.0)
            QVERIFY(std::abs(b.bbox.width - 120) <= 2 && std::abs(b.bbox.height - 40) <= 2);
        QVERIFY2(std::abs(b.perimeter - 320 * k) < 16, qPrintable(QString::number(b.perimeter)));
    }
}

void VisionTest::blob_locateBlob_hasNullOrientation() {
    Blob b;
    b.uv_C = {12.5, 40.25};
    b.mia_deg = 33;
    const Location loc = BlobAnalyzer::locateBlob(b);
    const LocationTuple t = loc.decompose();
    QCOMPARE(t.x, 12.5);
    QCOMPARE(t.y, 40.25);
    QCOMPARE(t.yaw, 0.0);
}

void VisionTest::model_asymmetricPart_sameFrameAtAnyTrainingRotation() {
    const CameraModel cam = sceneCamera();
    SceneMaker maker(cam);
    for (const std::string name : {"TE", "LA", "COIN"}) {
        Frame2 first;
        for (double deg : {0.0, 73.0, 151.0, 200.5, 311.0}) {
            const RenderResult rr =
                SceneRenderer(cam, lit()).renderWithTruth(maker.single(name, deg, 13.3, -7.6));
            const ShapeModel m = ShapeModel::train(name, rr.image);
            const Frame2 X = imageFrame(rr.parts[0]).inverse() *
                             Frame2{m.trainedOrigin().x, m.trainedOrigin().y, m.trainedAngleDeg()};
            if (deg == 0.0) {
                first = X;
                continue;
            }
            QVERIFY2(std::hypot(X.u - first.u, X.v - first.v) < 0.05 &&
                         std::abs(wrapDiff(X.deg, first.deg, 360)) < 0.05,
                     qPrintable(QString("%1 trained at %2 deg: frame (%3, %4, %5) vs (%6, %7, %8)")
                                    .arg(name.c_str())
                                    .arg(deg)
                                    .arg(X.u)
                                    .arg(X.v)
                                    .arg(X.deg)
                                    .arg(first.u)
                                    .arg(first.v)
                                    .arg(first.deg)));
        }
    }
}

void VisionTest::model_symmetry_detected_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<int>("order");
    QTest::newRow("LIG strip: 2-fold") << "LIG" << 2;
    QTest::newRow("WASHER: round") << "WASHER" << 0;
    QTest::newRow("LA plate: none") << "LA" << 1;
    QTest::newRow("TE: none") << "TE" << 1;
    QTest::newRow("COIN (mirror-symmetric only): none") << "COIN" << 1;
    QTest::newRow("NUT: 6-fold") << "NUT" << 6;
}

void VisionTest::model_symmetry_detected() {
    QFETCH(QString, name);
    QFETCH(int, order);
    const CameraModel cam = sceneCamera();
    const RenderResult rr =
        SceneRenderer(cam, lit()).renderWithTruth(SceneMaker(cam).single(name.toStdString(), 31));
    const ShapeModel m = ShapeModel::train(name.toStdString(), rr.image);
    QCOMPARE(m.symmetryOrder(), order);
}

void VisionTest::model_json_roundTripFindsTheSame() {
    Trained& T = trained();
    const ShapeModel& m = T.models.at("TE");
    const ShapeModel back = ShapeModel::fromJson(m.toJson());
    QCOMPARE(back.toJson(), m.toJson());
    const CameraModel cam = sceneCamera();
    const cv::Mat img =
        SceneRenderer(cam, lit(0.8)).render(SceneMaker(cam).single("TE", 111, 40, 20));
    ObjectFinder a, b;
    a.addModel(m);
    b.addModel(back);
    const auto ra = a.find(img), rb = b.find(img);
    QCOMPARE(static_cast<int>(ra.instances.size()), 1);
    QCOMPARE(static_cast<int>(rb.instances.size()), 1);
    QVERIFY(std::abs(ra.instances[0].u - rb.instances[0].u) < 1e-3);
    QVERIFY(std::abs(ra.instances[0].angle_deg - rb.instances[0].angle_deg) < 1e-3);
}

// The targets at reduced size. The scenes are drawn as VisionBench draws them (5-15
// parts, a quarter touching, gain 0.5-1.5, +/-30 % gradient in any direction, noise), from seeds
// VisionBench does not use (its scenes start at 0 and 1000), so that nothing here was tuned on.
static Score runScenes(int first_seed, int scenes, bool harder) {
    Trained& T = trained();
    SceneMaker maker(T.cam);
    Score sc;
    for (int s = 0; s < scenes; ++s) {
        std::mt19937 rng(static_cast<unsigned>(first_seed + s));
        std::vector<PlacedTruth> placed;
        SceneSpec spec;
        if (harder) {
            spec.distractors = 3;
            spec.covered = 1;
            spec.max_size_change = 0.05;
        }
        const Scene scene = maker.make(rng, spec, placed);
        RenderSettings rs = lit(0.5 + std::uniform_real_distribution<double>(0, 1)(rng));
        rs.gradient_deg = 360.0 * std::uniform_real_distribution<double>(0, 1)(rng);
        rs.seed = static_cast<std::uint64_t>(first_seed + 77 + s);
        if (harder) {
            rs.motion_blur_px = 3;
            rs.motion_blur_deg = 30;
            rs.random_highlights = 3;
        }
        const RenderResult rr = SceneRenderer(T.cam, rs).renderWithTruth(scene);
        evaluate(scene, rr, placed, T.finder.find(rr.image), sc);
    }
    for (const auto& m : sc.misses) qWarning("missed %s", m.c_str());
    return sc;
}

void VisionTest::edge_saturatedBrightSide_foundAtTheMidLevel() {
    // A dark plate's straight edge under a 3 px motion blur across it. At gain 0.8 nothing
    // clips; at gain 1.5 the belt (300 grey) saturates at 255 inside the blurred transition,
    // which cuts the bright half of the slope peak and moves its centroid into the part. Given
    // the surfaces' grey ratio (belt 200 over part 60, what a model measures at training), the
    // edge is found where the unclipped image has it.
    const CameraModel cam = sceneCamera(320, 256, 0.2);
    auto shape = std::make_shared<PartShape>();
    shape->name = "RECT";
    shape->outline = ShapeBuilder::rectangle({0, 0}, 30, 20);
    Scene scene;
    const Eigen::Vector3d xy = cam.backProject({160.37, 128.0}, 0);
    scene.addPart(shape, {xy.x(), xy.y(), 0});
    Polygon2d outline;
    std::vector<Polygon2d> holes;
    SceneRenderer(cam).projectPart(scene, scene.parts[0], outline, holes);
    double left = 1e9;
    for (const auto& q : outline) left = std::min(left, q.x());
    auto meanOffset = [&](double gain, float ratio) {
        RenderSettings rs = lit(gain, 0.0);
        rs.noise_sigma = 1.0;
        rs.motion_blur_px = 3;
        rs.motion_blur_deg = 0;
        const cv::Mat img = SceneRenderer(cam, rs).render(scene);
        double sum = 0;
        int n = 0;
        // From inside the part (dark) towards the belt (bright): rising grey along n.
        for (int v = 100; v < 156; ++v) {
            float t = 0, slope = 0;
            const cv::Point2f p(static_cast<float>(left + 0.3), static_cast<float>(v));
            if (EdgeExtractor::searchAlong(img, p, {-1, 0}, 3.0f, 1.0f, 2.0f, t, slope, ratio)) {
                sum += p.x - t - left;  // found edge minus true edge, px
                ++n;
            }
        }
        return n > 40 ? sum / n : 1e9;
    };
    const float ratio = 200.0f / 60.0f;
    const double unclipped = meanOffset(0.8, ratio), unclippedPlain = meanOffset(0.8, 0);
    const double clipped = meanOffset(1.5, ratio), clippedPlain = meanOffset(1.5, 0);
    qInfo(
        "edge offset: unclipped %.3f px (plain centroid %.3f), clipped %.3f px (plain centroid "
        "%.3f)",
        unclipped, unclippedPlain, clipped, clippedPlain);
    QVERIFY(std::abs(unclipped - unclippedPlain) <
            1e-9);  // nothing clipped: the centroid as before
    QVERIFY2(std::abs(clippedPlain - unclipped) > 0.15,
             "the plain centroid should show the bias this guards");
    QVERIFY2(std::abs(clipped - unclipped) < 0.05,
             qPrintable(QString("clipped edge %1 px off").arg(clipped - unclipped)));
}

void VisionTest::find_touchingScenes_targetsMet() {
    // Recall and precision >= 99.5 %: with ~100 parts, no miss and no false instance.
    const Score sc = runScenes(3000, 11, false);
    const double recall = double(sc.hits) / sc.truths,
                 precision = double(sc.detections - sc.wrong) / sc.detections;
    const double rmsPos = std::sqrt(sc.se_pos / sc.n), rmsAng = std::sqrt(sc.se_ang / sc.n);
    qInfo("touching: recall %.4f precision %.4f pos RMS %.4f px angle RMS %.4f deg (%d truths)",
          recall, precision, rmsPos, rmsAng, sc.truths);
    QVERIFY2(sc.truths >= 90, qPrintable(QString("only %1 parts").arg(sc.truths)));
    QVERIFY2(recall >= 0.995,
             qPrintable(QString("recall %1, missed %2").arg(recall).arg(sc.misses.size())));
    QVERIFY2(precision >= 0.995, qPrintable(QString("precision %1").arg(precision)));
    QVERIFY2(rmsPos <= 0.05, qPrintable(QString("position RMS %1 px").arg(rmsPos)));
    QVERIFY2(rmsAng <= 0.03, qPrintable(QString("angle RMS %1 deg").arg(rmsAng)));
}

void VisionTest::find_harderScenes_targetsMet() {
    // Distractors, motion blur 3 px, highlights, sizes +/-5 %, a covered part per scene: recall
    // >= 99 % (on 100+ parts: one miss at most) with no distractor reported, and the same pose
    // accuracy (covered parts are counted for recall, not for pose). The misses seen are parts
    // lying on another: the renderer draws no edge where a part lies over a part (same grey),
    // so such a part shows only part of its outline, like a covered one.
    const Score sc = runScenes(4000, 11, true);
    const double recall = double(sc.hits) / sc.truths,
                 precision = double(sc.detections - sc.wrong) / sc.detections;
    const double rmsPos = std::sqrt(sc.se_pos / sc.n), rmsAng = std::sqrt(sc.se_ang / sc.n);
    qInfo(
        "harder: recall %.4f precision %.4f pos RMS %.4f px angle RMS %.4f deg (%d truths, %d "
        "distractors reported)",
        recall, precision, rmsPos, rmsAng, sc.truths, sc.distractor_reports);
    QVERIFY2(sc.truths >= 100,
             qPrintable(QString("only %1 parts: 99 % is not resolved").arg(sc.truths)));
    QVERIFY2(recall >= 0.99,
             qPrintable(QString("recall %1, missed %2").arg(recall).arg(sc.misses.size())));
    QCOMPARE(sc.distractor_reports, 0);
    QVERIFY2(rmsPos <= 0.05, qPrintable(QString("position RMS %1 px").arg(rmsPos)));
    QVERIFY2(rmsAng <= 0.03, qPrintable(QString("angle RMS %1 deg").arg(rmsAng)));
}

void VisionTest::find_distractorsAndTexture_giveNoInstance() {
    Trained& T = trained();
    const CameraModel cam = sceneCamera();
    SceneMaker maker(cam);
    std::mt19937 rng(77);
    std::vector<PlacedTruth> placed;
    SceneSpec spec;
    spec.min_parts = spec.max_parts = 0;
    spec.distractors = 10;
    const Scene scene = maker.make(rng, spec, placed);
    QVERIFY(scene.parts.size() >= 8);
    RenderSettings rs = lit();
    rs.texture_grey = 6;
    const FindResult fr = T.finder.find(SceneRenderer(cam, rs).render(scene));
    for (const auto& in : fr.instances)
        qWarning("reported %s at (%.1f, %.1f) score %.2f", in.model.c_str(), in.u, in.v, in.score);
    QCOMPARE(static_cast<int>(fr.instances.size()), 0);
    // Texture alone.
    const FindResult empty = T.finder.find(SceneRenderer(cam, rs).render(Scene{}));
    QCOMPARE(static_cast<int>(empty.instances.size()), 0);
}

// Parts of other colours, every other part in one frame: on a grey belt, lighter than it where the
// classes were trained darker; on a light belt, a light grey, a quarter of the others' contrast.
// Every part is found, none falsely, with the accuracy of one-colour scenes; the others were
// belt to a segmentation of one polarity, or below its threshold.
void VisionTest::find_partsOfOtherColours_allFoundAsAccurately_data() {
    QTest::addColumn<double>("belt");
    QTest::addColumn<double>("part");
    QTest::addColumn<double>("other");
    QTest::newRow("lighter than the belt") << 128.0 << 45.0 << 215.0;
    QTest::newRow("faint, a quarter of the contrast") << 200.0 << 60.0 << 165.0;
}

void VisionTest::find_partsOfOtherColours_allFoundAsAccurately() {
    QFETCH(double, belt);
    QFETCH(double, part);
    QFETCH(double, other);
    Trained& T = trained();
    SceneMaker maker(T.cam);
    Score sc;
    int others = 0;
    for (int s = 0; s < 4; ++s) {
        std::mt19937 rng(static_cast<unsigned>(5200 + s));
        std::vector<PlacedTruth> placed;
        const Scene scene = maker.make(rng, SceneSpec{}, placed);
        RenderSettings rs = lit(0.9 + 0.1 * s);
        rs.belt_grey = belt;
        rs.seed = static_cast<std::uint64_t>(5300 + s);
        for (size_t i = 0; i < scene.parts.size(); ++i)
            if (i % 2 == 1) {
                rs.part_grey_by_id[scene.parts[i].id] = other;
                ++others;
            } else {
                rs.part_grey_by_id[scene.parts[i].id] = part;
            }
        const RenderResult rr = SceneRenderer(T.cam, rs).renderWithTruth(scene);
        evaluate(scene, rr, placed, T.finder.find(rr.image), sc);
    }
    for (const auto& m : sc.misses) qWarning("missed %s", m.c_str());
    const double rmsPos = std::sqrt(sc.se_pos / sc.n), rmsAng = std::sqrt(sc.se_ang / sc.n);
    qInfo("%d of %d found (%d of the other colour), %d false, pos RMS %.4f px, angle RMS %.4f deg",
          sc.hits, sc.truths, others, sc.wrong, rmsPos, rmsAng);
    QVERIFY(others >= 12);
    QCOMPARE(sc.hits, sc.truths);
    QCOMPARE(sc.wrong, 0);
    QVERIFY2(rmsPos <= 0.05, qPrintable(QString("position RMS %1 px").arg(rmsPos)));
    QVERIFY2(rmsAng <= 0.03, qPrintable(QString("angle RMS %1 deg").arg(rmsAng)));
}

void VisionTest::find_coveredAndPartlyOutOfView_found() {
    Trained& T = trained();
    const CameraModel cam = sceneCamera();
    SceneMaker maker(cam);
    Score sc;
    int special = 0;
    for (int s = 0; s < 3; ++s) {
        std::mt19937 rng(900 + s);
        std::vector<PlacedTruth> placed;
        SceneSpec spec;
        spec.min_parts = 5;
        spec.max_parts = 7;
        spec.covered = 2;
        spec.partly_out = 2;
        const Scene scene = maker.make(rng, spec, placed);
        for (const auto& p : placed) special += (p.covered || p.partly_out) ? 1 : 0;
        const RenderResult rr = SceneRenderer(cam, lit()).renderWithTruth(scene);
        evaluate(scene, rr, placed, T.finder.find(rr.image), sc);
    }
    QVERIFY(special >= 6);
    for (const auto& m : sc.misses) qWarning("missed %s", m.c_str());
    QVERIFY2(sc.hits >= sc.truths - 1,
             qPrintable(QString("found %1 of %2").arg(sc.hits).arg(sc.truths)));
}

void VisionTest::find_glareOpenToAClippedBelt_partFoundShorterStripNot_data() {
    QTest::addColumn<QString>("part");
    QTest::addColumn<double>("spot_x_mm");  // the spot's centre, along x of the part frame
    // Of the part's area, what the spot saturates at unit gain (VisionBench's glare set: up to a
    // quarter).
    QTest::addColumn<double>("core_fraction");
    QTest::newRow("LIG, spot on its last hole (6%)") << "LIG" << 25.4 << 0.06;
    QTest::newRow("LIG, spot on its last hole (4%)") << "LIG" << 25.4 << 0.04;
    QTest::newRow("LIG, spot between its last two holes (8%)") << "LIG" << 19.0 << 0.08;
    QTest::newRow("LIG, spot on its end (6%)") << "LIG" << 31.0 << 0.06;
    QTest::newRow("TE, spot on one end of its bar (12%)") << "TE" << 12.7 << 0.12;
    QTest::newRow("TE, spot on the other end (8%)") << "TE" << -12.7 << 0.08;
    QTest::newRow("TE, spot on its junction (15%)") << "TE" << 0.0 << 0.15;
    QTest::newRow("COIN, spot on the end of an arm (10%)") << "COIN" << 25.4 << 0.1;
    QTest::newRow("LA, spot on its long edge (10%)") << "LA" << 30.0 << 0.1;
}

void VisionTest::find_glareOpenToAClippedBelt_partFoundShorterStripNot() {
    // An exposure that clips the whole belt (200 x 1.45), and a specular highlight saturating an
    // end of a part: its core runs into the clipped belt, so the mask shows the part one end
    // short, as a strip one hole shorter (LIG4) beside it shows it. The highlight's light fades
    // into the part over many pixels, the LIG4's end is a sharp edge: the part is found, the
    // LIG4 is not taken for a LIG.
    QFETCH(QString, part);
    QFETCH(double, spot_x_mm);
    QFETCH(double, core_fraction);
    Trained& T = trained();
    SceneMaker maker(T.cam);
    Scene scene = maker.single(part.toStdString(), 20, -60, -220);
    const Eigen::Vector2d xy = maker.pixelToTable(T.cam.width / 2.0 + 60, T.cam.height / 2.0 + 230);
    scene.addPart(samplePart("LIG4"), {xy.x(), xy.y(), 20});
    RenderSettings rs = lit(1.45, 0.0);
    rs.seed = 29;
    RenderSettings::Highlight h;
    const Eigen::Vector2d spot = scene.parts[0].pointInBase({spot_x_mm, 0});
    const Eigen::Vector2d uv =
        T.cam.project({spot.x(), spot.y(), imagedFaceZ(scene, scene.parts[0])});
    h.u = uv.x();
    h.v = uv.y();
    // 60 + 400 exp(-r^2 / 2 sigma^2) >= 255 within r^2 <= 1.44 sigma^2: a core of 4.5 sigma^2.
    h.sigma_px = std::sqrt(core_fraction * T.models.at(part.toStdString()).area() / 4.5);
    h.amplitude_grey = 400;
    h.on_parts_only = true;
    rs.highlights = {h};
    const cv::Mat image = SceneRenderer(T.cam, rs).render(scene);
    QVERIFY2(cv::countNonZero(image >= 250) > image.rows * image.cols / 2, "the belt is clipped");
    const FindResult fr = T.finder.find(image);
    const Frame2 E = modelFrameInImage(T.cam, scene, scene.parts[0],
                                       T.model_on_part.at(part.toStdString()), 1.0);
    const Eigen::Vector2d lig4 = scene.parts[1].pointInBase({0, 0});
    const Eigen::Vector2d lig4uv =
        T.cam.project({lig4.x(), lig4.y(), imagedFaceZ(scene, scene.parts[1])});
    QString found;
    int onPart = 0, onLig4 = 0;
    for (const auto& in : fr.instances) {
        found += QString(" %1 (%2, %3) %4;")
                     .arg(in.model.c_str())
                     .arg(in.u, 0, 'f', 1)
                     .arg(in.v, 0, 'f', 1)
                     .arg(in.score, 0, 'f', 2);
        if (in.model == part.toStdString() && std::hypot(in.u - E.u, in.v - E.v) < 1 &&
            std::abs(wrapDiff(in.angle_deg, E.deg, T.models.at(in.model).angleModulusDeg())) < 0.5)
            ++onPart;
        else if (std::hypot(in.u - lig4uv.x(), in.v - lig4uv.y()) < 100)
            ++onLig4;
    }
    QVERIFY2(onPart == 1,
             qPrintable(QString("the %1 with the glare, at (%2, %3), not found; found:")
                            .arg(part)
                            .arg(E.u, 0, 'f', 1)
                            .arg(E.v, 0, 'f', 1) +
                        found));
    QVERIFY2(onLig4 == 0, qPrintable("the LIG4 reported; found:" + found));
    QCOMPARE(static_cast<int>(fr.instances.size()), 1);
}

void VisionTest::truth_modelFrameOfRaisedOrResizedPart_isWhereTheRendererDrawsIt() {
    // The model frame's origin is the part's imaged centroid C (ShapeModel), so wherever the
    // part lies, at whatever height and size, modelFrameInImage must give the renderer's own
    // centroid of the projected face, and its axis the projected face's MIA (mod 180). The
    // earlier truth (the training image's pixel offset scaled by the size alone) missed the
    // magnification of a part lying on another by 0.2-0.3 px for COIN and TE.
    Trained& T = trained();
    for (const auto& name : samplePartNames()) {
        for (const double base_mm : {0.0, 3.5, 7.0})
            for (const double size : {0.95, 1.0, 1.05}) {
                Scene scene;
                const Eigen::Vector3d xy = T.cam.backProject({401.3, 587.9}, 0);
                scene.addPart(scaledShape(samplePart(name), size), {xy.x(), xy.y(), 131.0},
                              base_mm);
                const PartTruth t = SceneRenderer(T.cam, lit()).truth(scene).front();
                const Frame2 E =
                    modelFrameInImage(T.cam, scene, scene.parts[0], T.model_on_part.at(name), size);
                const double dC = std::hypot(E.u - t.uv_C.x(), E.v - t.uv_C.y());
                // The trained origin is the segmentation's C of a rendered, noisy image: a few
                // thousandths of a pixel off the polygon's.
                QVERIFY2(dC < 0.02,
                         qPrintable(QString("%1 on %2 mm, size %3: model origin %4 px from C")
                                        .arg(name.c_str())
                                        .arg(base_mm)
                                        .arg(size)
                                        .arg(dC)));
                QVERIFY2(std::abs(wrapDiff(E.deg, t.mia_deg, 180)) < 0.05,
                         qPrintable(QString("%1: axis %2 vs MIA %3")
                                        .arg(name.c_str())
                                        .arg(E.deg)
                                        .arg(t.mia_deg)));
            }
    }
}

// The issue-3 notch scene: an LA tucked into a COIN's L-shaped notch, its square corner in the
// COIN's inner corner, its two straight edges along the COIN's two arms with `gap` mm between
// (PartLibrary: the COIN's arms run along +x and +y of its frame, its inner corner at (w/2, w/2);
// the LA's frame is its square corner, its edges along +x and +y).
static Scene notchScene(const CameraModel& cam, double deg, double gap) {
    Scene scene;
    const Eigen::Vector3d xy = cam.backProject({560.0, 540.0}, 0);
    scene.addPart(samplePart("COIN"), {xy.x(), xy.y(), deg});
    const double inner = meccano::kStripWidth / 2 + gap;
    const Eigen::Vector2d corner = scene.parts[0].pointInBase({inner, inner});
    scene.addPart(samplePart("LA"), {corner.x(), corner.y(), deg});
    return scene;
}

void VisionTest::arbiter_teAcrossCoinAndLaInItsNotch_isSuppressed_regression3() {
    // On the sample cell's rig, the notch scene at 110 deg gave a TE lying across the COIN and
    // the LA, its five holes on theirs, at (513.99, 502.35) px, 160.17 deg, scale 1.01, refined
    // score 0.711: all its material is on parts and its holes are open, so verify() passes it.
    // Beside the COIN and the LA at their true poses it must go: it claims edges (their holes'
    // rims) deep inside the LA, which a part lying under the LA could not show.
    Trained& T = trained("cell");
    const Scene scene = notchScene(T.cam, 110, 0.1);
    RenderSettings rs = cellLight();
    rs.seed = 113;
    const cv::Mat image = SceneRenderer(T.cam, rs).render(scene);
    cv::Mat half;
    cv::resize(image, half, cv::Size(image.cols / 2, image.rows / 2), 0, 0, cv::INTER_AREA);
    const CandidateArbiter arbiter(Segmenter().segment(half).mask, 0.03, 0.6);
    const ModelFootprint coinFp(T.models.at("COIN")), laFp(T.models.at("LA")),
        teFp(T.models.at("TE"));
    auto candidate = [&](const std::string& name, const ModelFootprint& fp, double u, double v,
                         double deg, double s, double score) {
        Candidate c;
        c.model = &T.models.at(name);
        c.footprint = &fp;
        c.pose = {u, v, deg * M_PI / 180, s, score};
        return c;
    };
    std::vector<Candidate> cands;
    for (size_t i = 0; i < 2; ++i) {
        const std::string name = i == 0 ? "COIN" : "LA";
        const Frame2 E =
            modelFrameInImage(T.cam, scene, scene.parts[i], T.model_on_part.at(name), 1.0);
        cands.push_back(candidate(name, i == 0 ? coinFp : laFp, E.u, E.v, E.deg, 1.0, 1.0));
    }
    const Candidate te = candidate("TE", teFp, 513.99, 502.35, 160.17, 1.01, 0.711);
    QVERIFY2(arbiter.verify(te),
             "the TE across both parts passes the mask test (this is why it needs more)");
    cands.push_back(te);
    const std::vector<Candidate> kept = arbiter.suppress(cands);
    QStringList names;
    for (const auto& c : kept) names << c.model->name().c_str();
    QCOMPARE(names.join(","), QString("COIN,LA"));
}

void VisionTest::find_laInCoinNotch_bothFound_regression3_data() {
    QTest::addColumn<QString>("rig");
    QTest::addColumn<double>("deg");
    QTest::addColumn<double>("gap");
    QTest::newRow("test rig, 0 deg, 0.1 mm") << "test" << 0.0 << 0.1;
    QTest::newRow("test rig, 37 deg, 0.1 mm") << "test" << 37.0 << 0.1;
    QTest::newRow("test rig, 60 deg, 0.1 mm") << "test" << 60.0 << 0.1;
    QTest::newRow("test rig, 211.5 deg, 0.1 mm") << "test" << 211.5 << 0.1;
    QTest::newRow("test rig, 290 deg, 0.05 mm") << "test" << 290.0 << 0.05;
    QTest::newRow("cell rig, 0 deg, 0.1 mm") << "cell" << 0.0 << 0.1;
    QTest::newRow("cell rig, 90 deg, 0.1 mm") << "cell" << 90.0 << 0.1;
    QTest::newRow("cell rig, 110 deg, 0.1 mm") << "cell" << 110.0 << 0.1;
    QTest::newRow("cell rig, 140 deg, 0.1 mm") << "cell" << 140.0 << 0.1;
}

void VisionTest::find_laInCoinNotch_bothFound_regression3() {
    // Issue 3: an LA tucked into a COIN's L-shaped notch, its square corner in the COIN's inner
    // corner, its two straight edges along the COIN's two arms with ~0.1 mm gaps (PartLibrary:
    // the COIN's arms run along +x and +y of its frame, the inner corner at (w/2, w/2); the LA's
    // frame is its square corner with its edges along +x and +y). On the sample cell's rig at
    // 110 deg it lost the COIN and gave a false TE (score 0.71), the TE lying across both parts
    // with its five holes on theirs.
    QFETCH(QString, rig);
    QFETCH(double, deg);
    QFETCH(double, gap);
    Trained& T = trained(rig.toStdString());
    const Scene scene = notchScene(T.cam, deg, gap);
    RenderSettings rs = rig == "cell" ? cellLight() : lit(0.9);
    rs.seed = 3 + static_cast<int>(deg);
    const RenderResult rr = SceneRenderer(T.cam, rs).renderWithTruth(scene);
    const FindResult fr = T.finder.find(rr.image);
    QString found;
    for (const auto& in : fr.instances)
        found += QString(" %1 (%2, %3) score %4;")
                     .arg(in.model.c_str())
                     .arg(in.u, 0, 'f', 2)
                     .arg(in.v, 0, 'f', 2)
                     .arg(in.score, 0, 'f', 3);
    // Still open: in these rows ObjectFinder's coarse search (non-maximum suppression and
    // tracking, not the arbiter) loses the part(s): their top-level candidates already start
    // ~15 px and ~15 deg off and tracking drops them. At 110 deg it loses both, and then nothing
    // contradicts the TE lying across them (arbiter_teAcrossCoinAndLaInItsNotch_... shows that it
    // goes as soon as the COIN and the LA are there).
    const QString tag = QTest::currentDataTag();
    const bool coinLost = tag.startsWith("cell rig, 110");
    // At 90 deg the LA is found since a top-level claim that fails further down gives back the
    // candidates it held off (ObjectFinder's trackDown).
    const bool laLost = tag.startsWith("cell rig, 110") || tag.startsWith("cell rig, 140");
    const char* why = "lost by ObjectFinder's coarse search (issue 3, still open)";
    // Nothing but these two parts, each once.
    std::map<std::string, int> count;
    for (const auto& in : fr.instances) ++count[in.model];
    if (coinLost && laLost) QEXPECT_FAIL("", why, Continue);
    QVERIFY2(static_cast<int>(fr.instances.size()) == count["COIN"] + count["LA"] &&
                 count["COIN"] <= 1 && count["LA"] <= 1,
             qPrintable("found:" + found));
    for (size_t i = 0; i < 2; ++i) {
        const std::string name = i == 0 ? "COIN" : "LA";
        const Frame2 E =
            modelFrameInImage(T.cam, scene, scene.parts[i], T.model_on_part.at(name), 1.0);
        double err = 1e9;
        for (const auto& in : fr.instances)
            if (in.model == name && std::abs(wrapDiff(in.angle_deg, E.deg, 360)) < 1)
                err = std::min(err, std::hypot(in.u - E.u, in.v - E.v));
        if ((name == "LA" && laLost) || (name == "COIN" && coinLost))
            QEXPECT_FAIL("", why, Continue);
        QVERIFY2(err < 1, qPrintable(QString("%1 at (%2, %3) not found; found:")
                                         .arg(name.c_str())
                                         .arg(E.u, 0, 'f', 2)
                                         .arg(E.v, 0, 'f', 2) +
                                     found));
        // The 0.4-0.5 px gaps merge the two parts' edges into one shallow dip, whose slope peaks
        // lie inside each part: the LA, with two of its four sides on the gaps, is found up to
        // ~0.41 px off (the 90-degree row).
        if (err < 1)
            QVERIFY2(err < 0.45,
                     qPrintable(QString("%1 found %2 px off").arg(name.c_str()).arg(err)));
    }
}

void VisionTest::badInput_clearErrors() {
    Trained& T = trained();
    QVERIFY_EXCEPTION_THROWN(T.finder.find(cv::Mat()), std::invalid_argument);
    QVERIFY_EXCEPTION_THROWN(Segmenter().segment(cv::Mat()), std::invalid_argument);
    // Corrupt image data: what imdecode makes of it is empty, and that is refused clearly.
    std::vector<uchar> junk = {0x89, 'P', 'N', 'G', 1, 2, 3, 4, 5};
    QVERIFY_EXCEPTION_THROWN(T.finder.find(cv::imdecode(junk, cv::IMREAD_GRAYSCALE)),
                             std::invalid_argument);
    QVERIFY_EXCEPTION_THROWN(T.finder.find(cv::Mat(100, 100, CV_32FC2)), std::invalid_argument);
    const CameraModel cam = sceneCamera();
    try {
        ShapeModel::train("X", SceneRenderer(cam, lit()).render(Scene{}));
        QFAIL("no part accepted");
    } catch (const std::runtime_error& e) {
        QVERIFY2(QString(e.what()).contains("no part"), e.what());
    }
    Scene two = SceneMaker(cam).single("TE", 0, -300, 0);
    two.addPart(samplePart("LIG"), {two.parts[0].pose.x + 60, two.parts[0].pose.y, 0});
    try {
        ShapeModel::train("X", SceneRenderer(cam, lit()).render(two));
        QFAIL("two parts accepted");
    } catch (const std::runtime_error& e) {
        QVERIFY2(QString(e.what()).contains("2 separate parts"), e.what());
    }
    for (const std::string bad : {"", "{", "[1,2]", "{\"format\":\"visguide.shape_model\"}",
                                  "{\"format\":\"png\",\"name\":\"x\"}"}) {
        try {
            ShapeModel::fromJson(bad);
            QFAIL("bad JSON accepted");
        } catch (const std::runtime_error& e) {
            QVERIFY2(QString(e.what()).startsWith("ShapeModel::fromJson"), e.what());
        }
    }
}

QTEST_GUILESS_MAIN(VisionTest)
#include "VisionTest.moc"

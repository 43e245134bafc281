// Near symmetry (vision/NearSymmetry): a part whose outline nearly repeats under a turn (a bar
// with its waist a little off centre, symmetric to ShapeModel's coverage test) is found the right
// way round, where its edges fit, and not just the way the coarse search happened to take.
#include <QtTest>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "vision/NearSymmetry.h"
#include "vision/ObjectFinder.h"
#include "vision/ShapeModel.h"

using namespace visguide;

namespace {

constexpr int kSuper = 8;  // supersampling of the drawing, for anti-aliased edges

// The outline of a bar `length` x `width` px centred on the origin along +x, with a V-shaped
// waist `waist_depth` deep on both long sides whose centre lies `waist_shift` px along +x.
std::vector<cv::Point2d> barOutline(double length, double width, double waist_shift,
                                    double waist_depth) {
    const double hl = length / 2, hw = width / 2, ww = 14;  // waist half width
    return {{-hl, -hw},
            {waist_shift - ww, -hw},
            {waist_shift, -hw + waist_depth},
            {waist_shift + ww, -hw},
            {hl, -hw},
            {hl, hw},
            {waist_shift + ww, hw},
            {waist_shift, hw - waist_depth},
            {waist_shift - ww, hw},
            {-hl, hw}};
}

struct Placed {
    cv::Point2d centre;  // where the outline's origin goes, px
    double turn_deg;
};

// Dark parts (grey 40) on a belt of grey 200, each the outline turned and moved as placed.
cv::Mat drawParts(const std::vector<cv::Point2d>& outline, const std::vector<Placed>& parts,
                  cv::Size size) {
    cv::Mat big(size.height * kSuper, size.width * kSuper, CV_8U, cv::Scalar(200));
    for (const Placed& p : parts) {
        const double a = p.turn_deg * CV_PI / 180, c = std::cos(a), s = std::sin(a);
        std::vector<cv::Point> poly;
        for (const auto& q : outline) {
            // Pixel x's centre at x in both images: the drawing's pixels kSuper x ..
            // kSuper x + kSuper - 1 average into pixel x.
            const double x = (c * q.x - s * q.y + p.centre.x + 0.5) * kSuper - 0.5;
            const double y = (s * q.x + c * q.y + p.centre.y + 0.5) * kSuper - 0.5;
            poly.emplace_back(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)));
        }
        cv::fillPoly(big, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(40));
    }
    cv::Mat out;
    cv::resize(big, out, size, 0, 0, cv::INTER_AREA);
    cv::GaussianBlur(out, out, cv::Size(0, 0), 0.7);
    return out;
}

// Where the model's frame origin lands for a part placed at `p`, the model trained on the
// outline placed at `trained`.
cv::Point2d expectedOrigin(const ShapeModel& model, const Placed& trained, const Placed& p) {
    const cv::Point2d rel = model.trainedOrigin() - trained.centre;
    const double a = (p.turn_deg - trained.turn_deg) * CV_PI / 180;
    return p.centre + cv::Point2d(std::cos(a) * rel.x - std::sin(a) * rel.y,
                                  std::sin(a) * rel.x + std::cos(a) * rel.y);
}

}  // namespace

class NearSymmetryTest : public QObject {
    Q_OBJECT
  private slots:
    void turns_offCentreWaist_halfTurnNearlyRepeats() {
        const std::vector<cv::Point2d> bar = barOutline(240, 40, 3, 9);
        const Placed trained{{160, 120}, 10};
        const ShapeModel model = ShapeModel::train("BAR", drawParts(bar, {trained}, {320, 240}));
        QCOMPARE(model.symmetryOrder(), 2);  // symmetric to the coverage test
        const std::vector<NearTurn> turns = nearSymmetricTurns(model);
        QCOMPARE(turns.size(), size_t(1));
        QVERIFY2(std::abs(turns[0].turn - CV_PI) < 2 * CV_PI / 180, "not the half turn");
        QVERIFY(turns[0].agreement >= 0.7 && turns[0].agreement < 0.99);
    }

    void turns_centredWaist_noneAsTheOutlineRepeats() {
        const ShapeModel model = ShapeModel::train(
            "BAR", drawParts(barOutline(240, 40, 0, 9), {{{160, 120}, 0}}, {320, 240}));
        QVERIFY(nearSymmetricTurns(model).empty());
    }

    void turns_tee_none() {
        const std::vector<cv::Point2d> tee = {{-60, -50}, {60, -50}, {60, -25},  {12, -25},
                                              {12, 70},   {-12, 70}, {-12, -25}, {-60, -25}};
        const ShapeModel model =
            ShapeModel::train("TEE", drawParts(tee, {{{160, 120}, 0}}, {320, 240}));
        QCOMPARE(model.symmetryOrder(), 1);
        QVERIFY(nearSymmetricTurns(model).empty());
    }

    void find_offCentreWaist_everyPartTheRightWayRound_data() {
        QTest::addColumn<double>("waist_shift");
        QTest::newRow("3 px, 2-fold symmetric to the coverage test") << 3.0;
        QTest::newRow("8 px, asymmetric to it") << 8.0;
    }

    // Both ways round in one image, at several angles: every part at its own pose. Without the
    // turns the coarse search takes some parts the wrong way round, and the fit then lines up
    // the waist and misses the ends (score 0.81, the origin twice the shift along the bar).
    void find_offCentreWaist_everyPartTheRightWayRound() {
        QFETCH(double, waist_shift);
        const std::vector<cv::Point2d> bar = barOutline(240, 40, waist_shift, 9);
        const Placed trained{{160, 120}, 10};
        const ShapeModel model = ShapeModel::train("BAR", drawParts(bar, {trained}, {320, 240}));
        const std::vector<Placed> parts = {{{180, 100}, 10},    {{500, 100}, 190},
                                           {{180, 300}, 75},    {{500, 300}, 255},
                                           {{300, 480}, 172.5}, {{640, 480}, 352.5}};
        const cv::Mat image = drawParts(bar, parts, {820, 600});
        ObjectFinder finder;
        finder.addModel(model);
        const FindResult found = finder.find(image);
        QCOMPARE(found.instances.size(), parts.size());
        for (const Placed& p : parts) {
            const cv::Point2d want = expectedOrigin(model, trained, p);
            const Instance* best = nullptr;
            for (const Instance& in : found.instances)
                if (!best || std::hypot(in.u - want.x, in.v - want.y) <
                                 std::hypot(best->u - want.x, best->v - want.y))
                    best = &in;
            const double off = std::hypot(best->u - want.x, best->v - want.y);
            QVERIFY2(off < 0.1, qPrintable(QString("part at %1 deg: %2 px off, score %3")
                                               .arg(p.turn_deg)
                                               .arg(off)
                                               .arg(best->score)));
            QVERIFY(best->score > 0.97);
        }
    }
};

QTEST_APPLESS_MAIN(NearSymmetryTest)
#include "NearSymmetryTest.moc"

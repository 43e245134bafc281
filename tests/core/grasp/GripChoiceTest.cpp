// The one grip decision (grasp/GripChoice) on synthetic masks, 0.25 mm per pixel, 1280 x 1024:
// the order of grips and turns, the belt doubt, the caller's reach rule, and a window of the
// image deciding as the whole image does (the conveyor's run tests windows, locate the image).
#include <QtTest>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "calib/Calibration.h"
#include "grasp/ClearGripImage.h"
#include "grasp/GraspFrames.h"
#include "grasp/GripChoice.h"

using namespace visguide;

namespace {

constexpr double kMmPerPx = 0.25;

// base x = 0.25 u, base y = 256 - 0.25 v (a down-looking camera's reflection); vis = base.
Calibration syntheticCalibration() {
    Calibration c;
    c.H_base_px << kMmPerPx, 0, 0, 0, -kMmPerPx, 256, 0, 0, 1;
    c.image_width = 1280;
    c.image_height = 1024;
    return c;
}

void fillVisDisc(cv::Mat& mask, const Calibration& calib, const Eigen::Vector2d& c, double r_mm) {
    const Eigen::Vector2d uv = calib.visToPixel(c);
    cv::circle(mask, cv::Point(int(std::lround(uv.x())), int(std::lround(uv.y()))),
               int(std::lround(r_mm / kMmPerPx)), cv::Scalar(255), cv::FILLED);
}

// A strip 60 x 10 mm along x at C (order 2: it looks the same turned by 180 degrees), held
// across its width 20 mm from C along x: turned by 180 the same grip holds the other end.
const Eigen::Vector2d kC(160, -128);
Grip endGrip() {
    Grip g;
    g.gs = {20, 0, 0, 3, 0};
    g.opening_mm = 14;
    g.fingers = {{4, 8}, {4, 8}};
    g.safety_margin_mm = 0.5;
    return g;
}
cv::Mat stripMask(const Calibration& calib) {
    cv::Mat mask = cv::Mat::zeros(1024, 1280, CV_8U);
    const Eigen::Vector2d a = calib.visToPixel(kC + Eigen::Vector2d(-30, -5));
    const Eigen::Vector2d b = calib.visToPixel(kC + Eigen::Vector2d(30, 5));
    cv::rectangle(mask, cv::Point(int(a.x()), int(b.y())), cv::Point(int(b.x()), int(a.y())),
                  cv::Scalar(255), cv::FILLED);
    return mask;
}
// A neighbour under the +x end's fingers.
void blockPlusEnd(cv::Mat& mask, const Calibration& calib) {
    fillVisDisc(mask, calib, kC + Eigen::Vector2d(20, 9), 3);
}

}  // namespace

class GripChoiceTest : public QObject {
    Q_OBJECT

  private slots:
    void blockedEnd_theSymmetricTurnHoldsTheOtherEnd() {
        const Calibration calib = syntheticCalibration();
        cv::Mat mask = stripMask(calib);
        const ClearGripImage free_image(mask, kMmPerPx);
        GripChoice c = chooseGrip(free_image, calib, {endGrip()}, 2, kC, 0, 1);
        QCOMPARE(c.chosen, 0);
        QCOMPARE(c.grips[0].turn, 0);

        blockPlusEnd(mask, calib);
        const ClearGripImage blocked(mask, kMmPerPx);
        c = chooseGrip(blocked, calib, {endGrip()}, 2, kC, 0, 1);
        QCOMPARE(c.chosen, 0);
        QCOMPARE(c.grips[0].turn, 1);
        QCOMPARE(c.grips[0].turn_deg, 180.0);
        // The grip's point is now the other end: C - (20, 0).
        QVERIFY(
            (c.grips[0].X_vis_obj.translation().head<2>() - (kC - Eigen::Vector2d(20, 0))).norm() <
            1e-9);
        // Without the symmetry the part has no clear grip, and says why.
        c = chooseGrip(blocked, calib, {endGrip()}, 1, kC, 0, 1);
        QCOMPARE(c.chosen, -1);
        QVERIFY2(c.why_none.find("grip 1 not clear: finger") != std::string::npos,
                 c.why_none.c_str());
    }

    void orderTaught_isTheOrderOfPreference() {
        const Calibration calib = syntheticCalibration();
        cv::Mat mask = stripMask(calib);
        Grip middle = endGrip();
        middle.gs.x_off = 0;
        const ClearGripImage image(mask, kMmPerPx);
        const GripChoice c = chooseGrip(image, calib, {endGrip(), middle}, 2, kC, 0, 1);
        QCOMPARE(c.chosen, 0);
        QCOMPARE(int(c.grips.size()), 2);
        QCOMPARE(c.grips[1].grip, 1);
        QVERIFY(c.grips[1].clear);
    }

    void doubtfulBelt_noGripIsClear() {
        const Calibration calib = syntheticCalibration();
        const ClearGripImage image(stripMask(calib), kMmPerPx);
        const GripChoice c =
            chooseGrip(image, calib, {endGrip()}, 2, kC, 0, 1, true, "mostly part");
        QCOMPARE(c.chosen, -1);
        QVERIFY(!c.grips[0].clear);
        QVERIFY2(c.why_none.find("doubtful (mostly part)") != std::string::npos,
                 c.why_none.c_str());
    }

    void reachRule_passesOverAnUnreachableTurn() {
        const Calibration calib = syntheticCalibration();
        const ClearGripImage image(stripMask(calib), kMmPerPx);
        // The arm reaches only x < C's x: the -x end (turn 1) is the one it can take.
        const ReachRule westOnly = [](const Location& X_base_tool, std::string* why) {
            const bool ok = X_base_tool.translation().x() < kC.x();
            if (!ok && why && why->empty()) *why = "east of C";
            return ok;
        };
        GripChoice c = chooseGrip(image, calib, {endGrip()}, 2, kC, 0, 1, false, {}, westOnly);
        QCOMPARE(c.chosen, 0);
        QCOMPARE(c.grips[0].turn, 1);
        QVERIFY(c.grips[0].reachable);
        c = chooseGrip(image, calib, {endGrip()}, 1, kC, 0, 1, false, {}, westOnly);
        QCOMPARE(c.chosen, -1);
        QVERIFY2(c.why_none == "grip 1 unreachable: east of C", c.why_none.c_str());
    }

    // The conveyor tests a window around each instance (ClearGripImage::ofWindow); over random
    // neighbours, instance poses and scales it decides exactly as the whole image.
    void window_decidesAsTheWholeImage() {
        const Calibration calib = syntheticCalibration();
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> U(0, 1);
        int clear = 0, turned = 0;
        for (int trial = 0; trial < 40; ++trial) {
            cv::Mat mask = cv::Mat::zeros(1024, 1280, CV_8U);
            const Eigen::Vector2d C(60 + 200 * U(rng), -200 + 150 * U(rng));
            const double theta = 360 * U(rng), scale = 0.9 + 0.2 * U(rng);
            for (int k = 0; k < 12; ++k)
                fillVisDisc(mask, calib, C + rotate2d(360 * U(rng), {8 + 24 * U(rng), 0}),
                            2 + 4 * U(rng));
            const ClearGripImage whole(mask, kMmPerPx);
            const Eigen::Vector2d uv = calib.visToPixel(C);
            const int half = 200;  // px: 50 mm, beyond every finger of these grips
            const cv::Rect win =
                cv::Rect(int(uv.x()) - half, int(uv.y()) - half, 2 * half + 1, 2 * half + 1) &
                cv::Rect(0, 0, 1280, 1024);
            const ClearGripImage window =
                ClearGripImage::ofWindow(mask(win).clone(), win.tl(), kMmPerPx, 0.3);
            Grip middle = endGrip();
            middle.gs.x_off = 0;
            const MultipleFingerprintModel grips{endGrip(), middle};
            const GripChoice a = chooseGrip(whole, calib, grips, 2, C, theta, scale);
            const GripChoice b = chooseGrip(window, calib, grips, 2, C, theta, scale);
            QCOMPARE(b.chosen, a.chosen);
            for (size_t g = 0; g < a.grips.size(); ++g) {
                QCOMPARE(b.grips[g].turn, a.grips[g].turn);
                QCOMPARE(b.grips[g].clear, a.grips[g].clear);
                for (size_t f = 0; f < a.grips[g].clearance.fingers.size(); ++f) {
                    const double ca = a.grips[g].clearance.fingers[f].clearance_mm;
                    const double cb = b.grips[g].clearance.fingers[f].clearance_mm;
                    QVERIFY2(std::abs(ca - cb) < 1e-4 || (ca > 40 && cb > 40),
                             qPrintable(QString("%1 vs %2").arg(ca).arg(cb)));
                }
            }
            clear += a.chosen >= 0 ? 1 : 0;
            turned += a.chosen >= 0 && a.grips[a.chosen].turn > 0 ? 1 : 0;
        }
        // The trials hold both outcomes and turned choices, or the comparison proves little.
        QVERIFY2(clear > 4 && clear < 36, qPrintable(QString::number(clear)));
        QVERIFY2(turned > 1, qPrintable(QString::number(turned)));
    }
};

QTEST_GUILESS_MAIN(GripChoiceTest)
#include "GripChoiceTest.moc"

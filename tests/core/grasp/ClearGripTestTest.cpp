// The clear-grip test (paper, section 5) on synthetic masks: 0.25 mm per pixel, 1280 x 1024.
#include <QtTest>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <random>

#include "calib/Calibration.h"
#include "grasp/ClearGripImage.h"
#include "grasp/ClearGripTest.h"
#include "grasp/FingerPrint.h"
#include "grasp/GraspFrames.h"

using namespace visguide;

namespace {

constexpr double kMmPerPx = 0.25;

// base x = 0.25 u, base y = 256 - 0.25 v: reflected like a down-looking camera; then vis is the
// base shifted by (0, 256): x_vis along +u, y_vis along -v.
Calibration syntheticCalibration() {
    Calibration c;
    c.H_base_px << kMmPerPx, 0, 0, 0, -kMmPerPx, 256, 0, 0, 1;
    c.image_width = 1280;
    c.image_height = 1024;
    return c;
}

cv::Mat emptyMask() { return cv::Mat::zeros(1024, 1280, CV_8U); }

// Fills a rectangle given in vis (centre, size along its own axes, heading) into the mask.
void fillVisRect(cv::Mat& mask, const Calibration& calib, const Eigen::Vector2d& c, double sx,
                 double sy, double heading_deg) {
    const Eigen::Vector2d ex = rotate2d(heading_deg, {1, 0}), ey = rotate2d(heading_deg, {0, 1});
    std::vector<cv::Point> pts;
    constexpr int kShift = 8;
    for (const auto& s : {Eigen::Vector2d(1, 1), Eigen::Vector2d(-1, 1), Eigen::Vector2d(-1, -1),
                          Eigen::Vector2d(1, -1)}) {
        const Eigen::Vector2d uv = calib.visToPixel(c + s.x() * sx / 2 * ex + s.y() * sy / 2 * ey);
        pts.emplace_back(int(std::lround(uv.x() * (1 << kShift))),
                         int(std::lround(uv.y() * (1 << kShift))));
    }
    cv::fillConvexPoly(mask, pts, cv::Scalar(255), cv::LINE_8, kShift);
}

// A part 10 mm across the closing direction, 30 mm along it, at C, with the model frame along
// the long side; the grip holds it across its width with an opening of 14 mm: each finger
// (4 x 8 mm) lies 2 mm beside the part.
const Eigen::Vector2d kC(160, -128);
Grip partGrip(double turn = 0) {
    Grip g;
    g.gs = {0, 0, 0, 3, 0};  // G = C, x_obj = x_vis: y_n = +y_vis closes across the 10 mm
    g.opening_mm = 14;
    g.fingers = {{4, 8}, {4, 8}};
    (void)turn;
    return g;
}
void fillPart(cv::Mat& mask, const Calibration& calib, double turn = 0,
              const Eigen::Vector2d& C = kC) {
    fillVisRect(mask, calib, C, 30, 10, turn);
}

FingerQuad pixelRect(double u0, double v0, double u1, double v1) {
    return {{Eigen::Vector2d(u0, v0), Eigen::Vector2d(u1, v0), Eigen::Vector2d(u1, v1),
             Eigen::Vector2d(u0, v1)}};
}

bool insideConvex(const FingerQuad& q, const Eigen::Vector2d& p) {
    int sign = 0;
    for (int k = 0; k < 4; ++k) {
        const Eigen::Vector2d a = q.uv[k], b = q.uv[(k + 1) % 4];
        const double cr = (b - a).x() * (p - a).y() - (b - a).y() * (p - a).x();
        if (std::abs(cr) < 1e-12) continue;
        const int s = cr > 0 ? 1 : -1;
        if (sign == 0)
            sign = s;
        else if (s != sign)
            return false;
    }
    return true;
}

// The share of each pixel of a 400 x 400 image (CV_32F) covered by a part given by `inside` (a
// point test in pixel coordinates), over the pixels of `cells` (8 x 8 subsamples per pixel).
template <typename Inside>
cv::Mat coverage(const cv::Rect& cells, Inside inside) {
    constexpr int kSub = 8;
    cv::Mat share = cv::Mat::zeros(400, 400, CV_32F);  // small: an image each
    for (int v = cells.y; v < cells.y + cells.height; ++v)
        for (int u = cells.x; u < cells.x + cells.width; ++u) {
            int covered = 0;
            for (int i = 0; i < kSub; ++i)
                for (int j = 0; j < kSub; ++j)
                    covered += inside(
                        Eigen::Vector2d(u - 0.5 + (i + 0.5) / kSub, v - 0.5 + (j + 0.5) / kSub));
            share.at<float>(v, u) = static_cast<float>(covered) / (kSub * kSub);
        }
    return share;
}

// The mask of such a part as the segmentation masks it at its worst: a pixel is foreground when
// more than `share` of it is part.
template <typename Inside>
cv::Mat coverageMask(const cv::Rect& cells, double share, Inside inside) {
    return coverage(cells, inside) > share;
}

// A right-angled corner of a 12 x 12 px part with its apex at `apex`, its bisector pointing
// along `out` (unit) away from the part.
struct PartCorner {
    Eigen::Vector2d apex, e1, e2;  // e1, e2: along the part's sides
    PartCorner(const Eigen::Vector2d& apex_, const Eigen::Vector2d& out) : apex(apex_) {
        const Eigen::Vector2d side(-out.y(), out.x());
        e1 = -(out + side) / std::sqrt(2.0);
        e2 = -(out - side) / std::sqrt(2.0);
    }
    bool operator()(const Eigen::Vector2d& p) const {
        const double x = (p - apex).dot(e1), y = (p - apex).dot(e2);
        return x > 0 && y > 0 && x < 12 && y < 12;
    }
    // A finger window whose corner lies `gap` px beyond the apex, facing it.
    FingerQuad fingerAt(double gap, const Eigen::Vector2d& out) const {
        const Eigen::Vector2d a = apex + gap * out;
        return {{a, a - 8 * e1, a - 8 * (e1 + e2), a - 8 * e2}};
    }
};

// (true gap, measured clearance) in px of a finger facing `corner` along `out`, its corner from
// 0.3 px over the apex to `last_step` steps of 0.15 px beyond it.
std::vector<std::pair<double, double>> gapSweep(const ClearGripImage& image,
                                                const PartCorner& corner,
                                                const Eigen::Vector2d& out, int last_step) {
    std::vector<std::pair<double, double>> sweep;
    for (int g = -2; g <= last_step; ++g) {
        const double gap = 0.15 * g;
        sweep.emplace_back(
            gap, image.measureFinger(corner.fingerAt(gap, out)).clearance_mm / image.mmPerPixel());
    }
    return sweep;
}

}  // namespace

class ClearGripTestTest : public QObject {
    Q_OBJECT

  private slots:
    void clearance_handMadeMask_data() {
        QTest::addColumn<double>("u0");
        QTest::addColumn<double>("u1");
        QTest::addColumn<double>("expected_mm");
        QTest::addColumn<int>("fg");
        // Foreground block: columns 100..119, rows 100..119. A free window's clearance is its
        // distance to the nearest fg centre less the part's reach from it (1.46 px for a mask at
        // the 30% cap), the outline's sampling (0.125) and the interpolation's slack (0.25):
        // 1.835 px in all. Window from u = 130: nearest fg centre 11 px: 9.165 px.
        const double less = 1.1 + 1.2 * 0.3 + 0.375;
        QTest::newRow("free, 11 px between centres")
            << 130.0 << 140.0 << (11 - less) * kMmPerPx << 0;
        QTest::newRow("free, 3 px between centres") << 122.0 << 140.0 << (3 - less) * kMmPerPx << 0;
        // Window over columns 115..119 (5 of them, rows 100..119 = 20): the deepest covered
        // centre is 5 px from the block's background.
        QTest::newRow("overlap 5 columns") << 115.0 << 125.0 << -5.0 * kMmPerPx << 100;
        QTest::newRow("overlap 1 column") << 119.0 << 125.0 << -1.0 * kMmPerPx << 20;
    }
    void clearance_handMadeMask() {
        QFETCH(double, u0);
        QFETCH(double, u1);
        QFETCH(double, expected_mm);
        QFETCH(int, fg);
        cv::Mat mask = emptyMask();
        mask(cv::Rect(100, 100, 20, 20)).setTo(255);
        const ClearGripImage image(mask, kMmPerPx);
        const FingerClearance f = image.measureFinger(pixelRect(u0, 100, u1, 119));
        QVERIFY2(std::abs(f.clearance_mm - expected_mm) < 1e-6,
                 qPrintable(QString::number(f.clearance_mm)));
        QCOMPARE(f.foreground_pixels, fg);
        QCOMPARE(f.noise_pixels, 0);
        QVERIFY(f.visible);
        QCOMPARE(f.pixels, int(std::floor(u1) - std::ceil(u0) + 1) * 20);
    }

    // A neighbour's edge at any sub-pixel position and direction, masked as the segmentation
    // does at its worst (a pixel is foreground when more than `share` of it is part: 30% is the
    // threshold's cap, vision/Segmenter.h; more on a noisy low-contrast frame, whose mask edge
    // share the image is given), and a finger beside it at any sub-pixel gap (negative: over
    // it): the clearance never exceeds the true gap, so at a margin of 0 a finger over the part
    // by any fraction of a pixel is never clear; and up to a share of half it is at most 2.5 px
    // below it, so a finger 3 px away is clear. (At half a pixel of reach, as before, a finger
    // 0.15 px over an edge along the columns read +0.15 px.)
    void clearance_subPixelEdges_neverOptimistic_data() {
        QTest::addColumn<double>("edge_deg");  // the edge's normal, from +u
        QTest::addColumn<double>("share");
        for (double share : {0.3, 0.45, 0.7}) {
            const QByteArray s = QByteArray::number(share);
            QTest::newRow("along the columns, " + s) << 0.0 << share;
            QTest::newRow("30 degrees, " + s) << 30.0 << share;
            QTest::newRow("diagonal, " + s) << 45.0 << share;
        }
    }
    void clearance_subPixelEdges_neverOptimistic() {
        QFETCH(double, edge_deg);
        QFETCH(double, share);
        const Eigen::Vector2d n(std::cos(edge_deg * M_PI / 180), std::sin(edge_deg * M_PI / 180));
        const Eigen::Vector2d t(-n.y(), n.x());
        const Eigen::Vector2d o(300, 300);
        int checked = 0;
        for (int e = 0; e < 10; ++e) {
            const double edge = 0.1 * e + 0.05;  // the part: (p - o) . n < edge
            const cv::Mat mask =
                coverageMask(cv::Rect(260, 260, 80, 80), share, [&](const Eigen::Vector2d& p) {
                    return (p - o).dot(n) < edge && (p - o).dot(t) > -40 && (p - o).dot(t) < 40 &&
                           (p - o).dot(n) > -30;
                });
            const ClearGripImage image(mask, cv::Mat(), kMmPerPx, share);
            for (int g = -4; g <= 20; ++g) {
                const double gap = 0.15 * g;
                const Eigen::Vector2d a = o + (edge + gap) * n - 10 * t;
                const Eigen::Vector2d b = a + 20 * t;
                const FingerQuad window{{a, b, b + 8 * n, a + 8 * n}};
                const double clearance_px = image.measureFinger(window).clearance_mm / kMmPerPx;
                QVERIFY2(clearance_px <= gap + 1e-9,
                         qPrintable(QString("edge %1, gap %2: clearance %3 px")
                                        .arg(edge)
                                        .arg(gap)
                                        .arg(clearance_px)));
                if (g == 20 && share <= 0.5) QVERIFY(clearance_px >= 0.5);
                if (gap <= 0) QVERIFY(clearance_px < 0);
                ++checked;
            }
        }
        QCOMPARE(checked, 250);
    }

    // The same at a right-angled corner of a part, at random sub-pixel positions and headings,
    // with a finger's corner facing it along its bisector: a corner pokes further past the
    // pixels the mask drops than an edge does (at a share of 0.7, 1.77 px from the nearest
    // solid centre), and two corners meet at that distance, not at its projection.
    void clearance_subPixelCorners_neverOptimistic() {
        std::mt19937 rng(20261221);
        std::uniform_real_distribution<double> unit(0, 1);
        int checked = 0;
        for (double share : {0.3, 0.5, 0.7, 0.9}) {
            for (int trial = 0; trial < 50; ++trial) {
                const double heading = 2 * M_PI * unit(rng);
                const Eigen::Vector2d out(std::cos(heading), std::sin(heading));  // the bisector
                const PartCorner corner({300 + unit(rng), 300 + unit(rng)}, out);
                const cv::Mat mask = coverageMask(cv::Rect(285, 285, 32, 32), share, corner);
                const ClearGripImage image(mask, cv::Mat(), kMmPerPx, share);
                for (const auto& [gap, clearance_px] : gapSweep(image, corner, out, 12)) {
                    QVERIFY2(clearance_px <= gap + 1e-9,
                             qPrintable(QString("share %1, heading %2: gap %3, clearance %4 px")
                                            .arg(share)
                                            .arg(heading)
                                            .arg(gap)
                                            .arg(clearance_px)));
                    if (gap <= 0) QVERIFY(clearance_px < 0);
                    ++checked;
                }
            }
        }
        QCOMPARE(checked, 4 * 50 * 15);
    }

    // Parts of two colours in one frame: the frame's level is the bright part's, and a pixel of
    // a dimmer part is called belt up to a larger share of it (the frame's share over the part's
    // own level). The clearance to the dim part is measured to its own, longer reach, and stays
    // what it was beside the bright part.
    void clearance_dimPartBesideABrightOne_neverOptimistic() {
        std::mt19937 rng(20261222);
        std::uniform_real_distribution<double> unit(0, 1);
        constexpr double kFrameShare = 0.3;  // threshold and noise over the bright part's level
        const auto bright = [](const Eigen::Vector2d& p) {
            return p.x() > 40.3 && p.x() < 80.3 && p.y() > 40.6 && p.y() < 80.6;
        };
        const cv::Mat bright_cover = coverage(cv::Rect(38, 38, 45, 45), bright);
        const FingerQuad beside_bright = pixelRect(82, 50, 90, 70);
        const double bright_alone =
            ClearGripImage(bright_cover > kFrameShare, cv::Mat(), kMmPerPx, kFrameShare)
                .measureFinger(beside_bright)
                .clearance_mm;
        int checked = 0;
        for (double dim_level : {0.35, 0.5, 0.7}) {
            for (int trial = 0; trial < 40; ++trial) {
                const double heading = 2 * M_PI * unit(rng);
                const Eigen::Vector2d out(std::cos(heading), std::sin(heading));
                const PartCorner corner({300 + unit(rng), 300 + unit(rng)}, out);
                const cv::Mat levels =
                    bright_cover + dim_level * coverage(cv::Rect(285, 285, 32, 32), corner);
                const ClearGripImage image(levels > kFrameShare, cv::Mat(), kMmPerPx, kFrameShare,
                                           levels);
                for (const auto& [gap, clearance_px] : gapSweep(image, corner, out, 14)) {
                    QVERIFY2(clearance_px <= gap + 1e-9,
                             qPrintable(QString("dim level %1, heading %2: gap %3, clearance %4 px")
                                            .arg(dim_level)
                                            .arg(heading)
                                            .arg(gap)
                                            .arg(clearance_px)));
                    ++checked;
                }
                QCOMPARE(image.measureFinger(beside_bright).clearance_mm, bright_alone);
            }
        }
        QCOMPARE(checked, 3 * 40 * 17);
    }

    void counts_matchBruteForceOverRandomWindows() {
        // The row-scan counts against a point-in-quad test of every pixel centre.
        std::mt19937 rng(5);
        cv::Mat mask = emptyMask();
        std::uniform_int_distribution<int> U(0, 1279), V(0, 1023);
        for (int i = 0; i < 300; ++i)
            cv::circle(mask, {U(rng), V(rng)}, 3 + i % 25, cv::Scalar(255), cv::FILLED);
        for (int i = 0; i < 2000; ++i) mask.at<uchar>(V(rng), U(rng)) = 255;  // noise
        const ClearGripImage image(mask, kMmPerPx);
        std::uniform_real_distribution<double> pu(-30, 1310), pv(-30, 1050), ang(-180, 180),
            len(1.5, 60);
        for (int t = 0; t < 300; ++t) {
            const Eigen::Vector2d c(pu(rng), pv(rng));
            const double a = ang(rng), w = len(rng), h = len(rng);
            const Eigen::Vector2d ex = rotate2d(a, {1, 0}) * w / 2,
                                  ey = rotate2d(a, {0, 1}) * h / 2;
            const FingerQuad q{{c + ex + ey, c - ex + ey, c - ex - ey, c + ex - ey}};
            int pixels = 0, fg = 0;
            for (int v = std::max(0, int(c.y() - 60)); v <= std::min(1023, int(c.y() + 60)); ++v)
                for (int u = std::max(0, int(c.x() - 60)); u <= std::min(1279, int(c.x() + 60));
                     ++u)
                    if (insideConvex(q, Eigen::Vector2d(u, v))) {
                        ++pixels;
                        fg += mask.at<uchar>(v, u) != 0;
                    }
            const FingerClearance f = image.measureFinger(q);
            QVERIFY2(std::abs(f.pixels - pixels) <= 0 && f.foreground_pixels == fg,
                     qPrintable(QString("window %1: %2/%3 vs %4/%5")
                                    .arg(t)
                                    .arg(f.pixels)
                                    .arg(f.foreground_pixels)
                                    .arg(pixels)
                                    .arg(fg)));
            // Anything but noise under the window makes the clearance negative.
            if (f.foreground_pixels > f.noise_pixels) QVERIFY(f.clearance_mm < 0);
        }
    }

    void clearGrip_freeFingers_areClear() {
        const Calibration calib = syntheticCalibration();
        for (double turn : {0.0, 30.0, -117.0, 180.0}) {
            cv::Mat mask = emptyMask();
            fillPart(mask, calib, turn);
            const ClearGripImage image(mask, calib.mmPerPixel());
            const GripClearance g = clearGripTest(image, calib, partGrip(), kC, turn);
            QVERIFY2(g.clear, g.reason.c_str());
            for (const FingerClearance& f : g.fingers) {
                QCOMPARE(f.foreground_pixels, 0);
                QCOMPARE(f.background_fraction, 1.0);
                // 2 mm beside the part: never more, and at most 2.5 px (rasterisation, the
                // part's reach from a pixel centre) less.
                QVERIFY2(f.clearance_mm <= 2.0 && f.clearance_mm > 2.0 - 2.5 * kMmPerPx,
                         qPrintable(QString::number(f.clearance_mm)));
            }
        }
    }

    void clearGrip_fingerOnTouchingNeighbour_isBlocked() {
        const Calibration calib = syntheticCalibration();
        for (double turn : {0.0, 30.0, -117.0}) {
            cv::Mat mask = emptyMask();
            fillPart(mask, calib, turn);
            // A second part touching the first along its +y side, reaching under finger 0.
            const Eigen::Vector2d n = kC + rotate2d(turn, {0, 10});
            fillVisRect(mask, calib, n, 30, 10, turn);
            const ClearGripImage image(mask, calib.mmPerPixel());
            const GripClearance g = clearGripTest(image, calib, partGrip(), kC, turn);
            QVERIFY(!g.clear);
            QVERIFY(!g.fingers[0].clear);
            QVERIFY(g.fingers[1].clear);
            QVERIFY(g.fingers[0].clearance_mm < 0);
            QVERIFY2(g.reason.find("finger 0 covers") != std::string::npos, g.reason.c_str());
        }
    }

    void clearGrip_neighbourHalfMillimetreAway_isBlockedWhenCovered_data() {
        QTest::addColumn<double>("overlap_mm");  // how far the neighbour reaches under finger 0
        QTest::newRow("under the whole finger") << 6.0;
        QTest::newRow("1 mm under the finger") << 1.0;
        QTest::newRow("0.5 mm (2 px) under the finger") << 0.5;
        QTest::newRow("0.25 mm (1 px) under the finger") << 0.25;
    }
    void clearGrip_neighbourHalfMillimetreAway_isBlockedWhenCovered() {
        QFETCH(double, overlap_mm);
        const Calibration calib = syntheticCalibration();
        cv::Mat mask = emptyMask();
        fillPart(mask, calib);
        // The finger's inner edge is at y = C + 7; a neighbour whose lower edge is 0.5 mm from
        // the part (y = C + 5.5) reaching up to C + 7 + overlap_mm.
        const double lo = kC.y() + 5.5, hi = kC.y() + 7 + overlap_mm;
        fillVisRect(mask, calib, {kC.x(), (lo + hi) / 2}, 30, hi - lo, 0);
        const ClearGripImage image(mask, calib.mmPerPixel());
        const GripClearance g = clearGripTest(image, calib, partGrip(), kC, 0);
        QVERIFY2(!g.clear, qPrintable(QString::number(g.fingers[0].clearance_mm)));
        QVERIFY(g.fingers[0].foreground_pixels > g.fingers[0].noise_pixels);
    }

    void clearGrip_neighbourBesideTheFinger_respectsTheSafetyMargin_data() {
        QTest::addColumn<double>("margin_mm");
        QTest::addColumn<bool>("clear");
        // A neighbour 0.5 mm from the part, ending 1 mm short of the finger.
        QTest::newRow("margin 0") << 0.0 << true;
        QTest::newRow("margin 0.5") << 0.5 << true;
        QTest::newRow("margin 1.5") << 1.5 << false;
        QTest::newRow("margin 3 (vendor advice)") << 3.0 << false;
    }
    void clearGrip_neighbourBesideTheFinger_respectsTheSafetyMargin() {
        QFETCH(double, margin_mm);
        QFETCH(bool, clear);
        const Calibration calib = syntheticCalibration();
        cv::Mat mask = emptyMask();
        fillPart(mask, calib);
        const double lo = kC.y() + 5.5, hi = kC.y() + 6.0;  // ends 1 mm below the finger
        fillVisRect(mask, calib, {kC.x(), (lo + hi) / 2}, 30, hi - lo, 0);
        const ClearGripImage image(mask, calib.mmPerPixel());
        Grip grip = partGrip();
        grip.safety_margin_mm = margin_mm;
        const GripClearance g = clearGripTest(image, calib, grip, kC, 0);
        QCOMPARE(g.clear, clear);
        QVERIFY2(
            g.fingers[0].clearance_mm <= 1.0 && g.fingers[0].clearance_mm > 1.0 - 2.5 * kMmPerPx,
            qPrintable(QString::number(g.fingers[0].clearance_mm)));
        if (!clear) QVERIFY2(g.reason.find("safety margin") != std::string::npos, g.reason.c_str());
    }

    void clearGrip_noisePixels_withinToleranceStillClear_butARealNeighbourNever() {
        const Calibration calib = syntheticCalibration();
        cv::Mat base = emptyMask();
        fillPart(base, calib);
        const Eigen::Vector2d c0 = calib.visToPixel(kC + Eigen::Vector2d(0, 9));  // finger 0
        const int u = int(std::lround(c0.x())), v = int(std::lround(c0.y()));
        struct Case {
            const char* name;
            std::vector<cv::Point> px;
            bool clear;
        };
        const std::vector<Case> cases = {
            {"one speck", {{u, v}}, true},
            {"two specks apart", {{u - 5, v}, {u + 5, v + 3}}, true},
            {"three specks: over tolerance", {{u - 5, v}, {u + 5, v + 3}, {u, v - 4}}, false},
            {"smallest part: 2 pixels", {{u, v}, {u + 1, v}}, false},
            {"diagonal pair", {{u, v}, {u + 1, v + 1}}, false},
            {"thin line 1 px wide",
             {{u - 3, v}, {u - 2, v}, {u - 1, v}, {u, v}, {u + 1, v}},
             false},
        };
        for (const Case& c : cases) {
            cv::Mat mask = base.clone();
            for (const cv::Point& p : c.px) mask.at<uchar>(p) = 255;
            const ClearGripImage image(mask, calib.mmPerPixel());
            const GripClearance g = clearGripTest(image, calib, partGrip(), kC, 0);
            QVERIFY2(g.clear == c.clear, c.name);
            QCOMPARE(g.fingers[0].foreground_pixels, int(c.px.size()));
            QVERIFY(g.fingers[0].background_fraction < 1.0);
            if (c.clear)
                QVERIFY2(g.fingers[0].clearance_mm <= 2.0 &&
                             g.fingers[0].clearance_mm > 2.0 - 2.5 * kMmPerPx,
                         c.name);
        }
        // A real neighbour whose corner alone (one pixel) pokes into the window: that pixel is
        // not isolated, so it blocks.
        cv::Mat mask = base.clone();
        mask(cv::Rect(u - 40, v - 40, 24, 24)).setTo(255);  // outside the window
        const Eigen::Vector2d cn = calib.visToPixel(kC + Eigen::Vector2d(-4, 7));  // window corner
        const int cu = int(std::ceil(cn.x())), cv_ = int(std::ceil(cn.y() - 1));
        mask(cv::Rect(cu - 10, cv_ - 10, 11, 11)).setTo(255);
        const ClearGripImage image(mask, calib.mmPerPixel());
        const GripClearance g = clearGripTest(image, calib, partGrip(), kC, 0);
        QVERIFY(g.fingers[0].foreground_pixels >= 1);
        QVERIFY(!g.clear);
    }

    void clearGrip_atTheImageBorder_followsTheViewingRule() {
        const Calibration calib = syntheticCalibration();
        // The part's top edge 2 mm from the image's top row (v = 0, y_vis = 0): finger 0 sticks
        // out of the image.
        const Eigen::Vector2d C(160, -7);
        cv::Mat mask = emptyMask();
        fillPart(mask, calib, 0, C);
        const ClearGripImage image(mask, calib.mmPerPixel());
        Grip grip = partGrip();
        GripClearance g = clearGripTest(image, calib, grip, C, 0);
        QVERIFY(!g.fingers[0].visible);
        QVERIFY(g.fingers[1].visible);
        QVERIFY(!g.clear);
        QVERIFY2(g.reason.find("outside the field of view") != std::string::npos, g.reason.c_str());
        grip.viewing = FingerViewing::OutsideIsClear;
        g = clearGripTest(image, calib, grip, C, 0);
        QVERIFY2(g.clear, g.reason.c_str());
        QVERIFY(g.fingers[0].pixels > 0);  // the part inside the image is still tested

        // Entirely outside the image.
        const Eigen::Vector2d Cout(160, 40);
        g = clearGripTest(image, calib, grip, Cout, 0);
        QCOMPARE(g.fingers[0].pixels, 0);
        QVERIFY(std::isinf(g.fingers[0].clearance_mm));
        QVERIFY(g.clear);
        grip.viewing = FingerViewing::OutsideIsNotClear;
        QVERIFY(!clearGripTest(image, calib, grip, Cout, 0).clear);

        // OutsideIsClear never excuses a part inside the image: a neighbour in the visible part.
        cv::Mat mask2 = mask.clone();
        fillVisRect(mask2, calib, {160, -0.5}, 30, 1.0, 0);
        const ClearGripImage image2(mask2, calib.mmPerPixel());
        grip.viewing = FingerViewing::OutsideIsClear;
        QVERIFY(!clearGripTest(image2, calib, grip, C, 0).clear);
    }

    void clearGrip_regionOfInterest_outsideIsOutOfView() {
        const Calibration calib = syntheticCalibration();
        cv::Mat mask = emptyMask();
        fillPart(mask, calib);
        const Eigen::Vector2d uv_C = calib.visToPixel(kC);
        // The region of interest ends between the part and finger 0 (fingers lie 2 mm beside
        // the part's long sides, along v): the inside is everything below that row.
        Grip grip = partGrip();
        const ClearGripImage whole(mask, calib.mmPerPixel());
        const GripClearance g_whole = clearGripTest(whole, calib, grip, kC, 0);
        QVERIFY2(g_whole.clear, g_whole.reason.c_str());
        int outside_finger = -1;
        double v_cut = 0;
        for (int f = 0; f < 2; ++f) {
            const double v = g_whole.quads[f].uv[0].y();
            if (v < uv_C.y()) {
                outside_finger = f;
                v_cut = std::max({g_whole.quads[f].uv[0].y(), g_whole.quads[f].uv[1].y(),
                                  g_whole.quads[f].uv[2].y(), g_whole.quads[f].uv[3].y()}) -
                        4;
            }
        }
        QVERIFY(outside_finger >= 0);
        cv::Mat roi = cv::Mat::zeros(mask.size(), CV_8U);
        roi.rowRange(int(std::ceil(v_cut)), roi.rows).setTo(255);
        // A part outside the region of interest, under finger 0: not seen.
        cv::Mat mask_with_outside = mask.clone();
        mask_with_outside.rowRange(0, int(v_cut) - 2).setTo(255);
        const ClearGripImage image(mask_with_outside, roi, calib.mmPerPixel(), 0.3);
        GripClearance g = clearGripTest(image, calib, grip, kC, 0);
        QVERIFY(!g.fingers[size_t(outside_finger)].visible);
        QVERIFY(g.fingers[size_t(1 - outside_finger)].visible);
        QVERIFY(!g.clear);
        QVERIFY2(g.reason.find("outside the field of view") != std::string::npos, g.reason.c_str());
        QCOMPARE(g.fingers[size_t(outside_finger)].foreground_pixels, 0);  // nothing seen there
        QVERIFY(g.fingers[size_t(outside_finger)].pixels > 0);
        QVERIFY(g.fingers[size_t(outside_finger)].pixels <
                g_whole.fingers[size_t(outside_finger)].pixels);
        grip.viewing = FingerViewing::OutsideIsClear;
        g = clearGripTest(image, calib, grip, kC, 0);
        QVERIFY2(g.clear, g.reason.c_str());
        // A roi of the wrong size is refused.
        QVERIFY_EXCEPTION_THROWN(ClearGripImage(mask, cv::Mat::zeros(10, 10, CV_8U), 0.25, 0.3),
                                 std::invalid_argument);
    }

    void collisionFreeGrasp_isTheFirstClearGrip() {
        const Calibration calib = syntheticCalibration();
        cv::Mat mask = emptyMask();
        fillPart(mask, calib);
        // A neighbour touching the part's +y side: across-the-width grips are blocked there.
        fillVisRect(mask, calib, kC + Eigen::Vector2d(0, 10), 30, 10, 0);
        const ClearGripImage image(mask, calib.mmPerPixel());
        Grip across = partGrip();
        Grip along = partGrip();  // closing along the 30 mm side: y_n = +x_vis at rz_off 90
        along.gs.rz_off = 90;
        along.opening_mm = 34;
        Grip offset = partGrip();  // across the width but at G shifted, still blocked
        offset.gs.x_off = 8;
        const MultipleFingerprintModel mfgp = {across, offset, along, along};
        const auto results = clearGripTests(image, calib, mfgp, kC, 0);
        QCOMPARE(int(results.size()), 4);
        QVERIFY(!results[0].clear && !results[1].clear && results[2].clear && results[3].clear);
        QCOMPARE(firstClearGrip(results), 2);
        QCOMPARE(firstClearGrip({results[0], results[1]}), -1);
        QCOMPARE(firstClearGrip({}), -1);
    }

    void badInput_throwsNamingTheProblem() {
        QVERIFY_EXCEPTION_THROWN(ClearGripImage(cv::Mat(), 0.25), std::invalid_argument);
        try {
            ClearGripImage(cv::Mat::zeros(10, 10, CV_8UC3), 0.25);
            QFAIL("a 3-channel mask was accepted");
        } catch (const std::invalid_argument& e) {
            QVERIFY2(QString(e.what()).contains("3 channel"), e.what());
        }
        QVERIFY_EXCEPTION_THROWN(ClearGripImage(emptyMask(), 0), std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(ClearGripImage(emptyMask(), NAN), std::invalid_argument);
        const ClearGripImage image(emptyMask(), 0.25);
        FingerQuad q = pixelRect(0, 0, 10, 10);
        q.uv[2].x() = NAN;
        QVERIFY_EXCEPTION_THROWN(image.measureFinger(q), std::invalid_argument);
        Grip g = partGrip();
        g.safety_margin_mm = -1;
        QVERIFY_EXCEPTION_THROWN(clearGripTest(image, g, {pixelRect(0, 0, 10, 10)}),
                                 std::invalid_argument);
        // No foreground anywhere: infinitely clear.
        QVERIFY(std::isinf(image.measureFinger(pixelRect(5, 5, 20, 20)).clearance_mm));
    }
};

QTEST_GUILESS_MAIN(ClearGripTestTest)
#include "ClearGripTestTest.moc"

// Segmenter's split into a per-frame belt model (fitBelt) and window masks (maskInWindow): a
// window's mask is the whole frame's there, bit for bit; and an input that is mostly part is
// flagged (belt_doubtful) instead of coming back as a plain empty mask (issue 6).
#include <QtTest>
#include <opencv2/imgproc.hpp>
#include <random>

#include "vision/Segmenter.h"

using namespace visguide;

namespace {
// `img` (CV_32F grey) with Gaussian noise of `sigma` grey, as 8-bit (saturating).
cv::Mat noisy8(cv::Mat img, double sigma, unsigned seed) {
    cv::Mat noise(img.size(), CV_32F);
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::NORMAL, 0, sigma);
    img += noise;
    cv::Mat out;
    img.convertTo(out, CV_8U);
    return out;
}

// A belt at `belt` grey with a lighting gradient, `parts` (rectangles and discs) at `part`
// grey, Gaussian noise; the empty belt alone with its own noise when `empty`.
cv::Mat synthetic(double belt, double part, double gradient, unsigned seed, bool empty = false) {
    cv::Mat img(512, 640, CV_32F);
    for (int y = 0; y < img.rows; ++y)
        for (int x = 0; x < img.cols; ++x)
            img.at<float>(y, x) =
                static_cast<float>(belt * (1 + gradient * (2.0 * x / img.cols - 1)));
    if (!empty) {
        const cv::Scalar p(part);
        cv::rectangle(img, cv::Rect(40, 30, 120, 50), p, cv::FILLED);
        cv::rectangle(img, cv::Rect(162, 30, 60, 50), p, cv::FILLED);  // touching, 2 px gap
        cv::circle(img, cv::Point(400, 300), 45, p, cv::FILLED, cv::LINE_AA);
        cv::circle(img, cv::Point(470, 300), 24, p, cv::FILLED, cv::LINE_AA);
        cv::rectangle(img, cv::Rect(560, 440, 80, 72), p, cv::FILLED);  // in the corner
        // A part larger than any window around it: 200 x 160 px.
        cv::rectangle(img, cv::Rect(0, 330, 200, 160), p, cv::FILLED);
    }
    return noisy8(img, 1.5, seed);
}

// A belt at 100 grey with a part block at 130 (contrast 0.3) and, along its right edge, one
// column per entry of `coverages` (from x = kStripX on, rows kStripTop to kStripBottom) holding
// that share of a part's area, Gaussian noise of `sigma` grey.
constexpr int kStripX = 320, kStripTop = 100, kStripBottom = 400;
cv::Mat edgeStrips(const std::vector<double>& coverages, double sigma, unsigned seed) {
    cv::Mat img(512, 640, CV_32F, cv::Scalar(100));
    img(cv::Range(kStripTop, kStripBottom), cv::Range(200, kStripX)).setTo(130);
    for (size_t i = 0; i < coverages.size(); ++i)
        img(cv::Range(kStripTop, kStripBottom), cv::Range(kStripX + int(i), kStripX + int(i) + 1))
            .setTo(100 + 30 * coverages[i]);
    return noisy8(img, sigma, seed);
}

// The share of column `i` of edgeStrips the mask calls part.
double partShareOfStrip(const Segmentation& seg, int i) {
    const cv::Mat column =
        seg.mask(cv::Range(kStripTop, kStripBottom), cv::Range(kStripX + i, kStripX + i + 1));
    return cv::countNonZero(column) / double(kStripBottom - kStripTop);
}

// A grey belt (128) with a dark part (50) and a light one (210) of each shape: a disc, a plate, a
// ring; Gaussian noise. The light ones are the fewer pixels, so the frame's polarity is dark.
cv::Mat bothPolarities(unsigned seed) {
    cv::Mat img(480, 640, CV_32F, cv::Scalar(128));
    for (int i = 0; i < 2; ++i) {
        const cv::Scalar grey(i == 0 ? 50 : 210);
        const int y = i == 0 ? 120 : 340, r = i == 0 ? 50 : 40;
        cv::circle(img, cv::Point(110, y), r, grey, cv::FILLED, cv::LINE_AA);
        cv::rectangle(img, cv::Rect(240, y - r, 2 * r + 40, 2 * r), grey, cv::FILLED);
        cv::circle(img, cv::Point(520, y), r, grey, cv::FILLED, cv::LINE_AA);
        cv::circle(img, cv::Point(520, y), r / 3, cv::Scalar(128), cv::FILLED, cv::LINE_AA);
    }
    cv::GaussianBlur(img, img, cv::Size(0, 0), 1.0);
    return noisy8(img, 2.0, seed);
}
// Where bothPolarities put the parts' insides (3 px in from every edge) and the belt (3 px out).
cv::Mat insideOfParts(int polarity_index) {
    cv::Mat m(480, 640, CV_8U, cv::Scalar(0));
    const int y = polarity_index == 0 ? 120 : 340, r = polarity_index == 0 ? 50 : 40;
    cv::circle(m, cv::Point(110, y), r - 3, cv::Scalar(255), cv::FILLED);
    cv::rectangle(m, cv::Rect(243, y - r + 3, 2 * r + 34, 2 * r - 6), cv::Scalar(255), cv::FILLED);
    cv::circle(m, cv::Point(520, y), r - 3, cv::Scalar(255), cv::FILLED);
    cv::circle(m, cv::Point(520, y), r / 3 + 3, cv::Scalar(0), cv::FILLED);
    return m;
}
cv::Mat beltOfBothPolarities() {
    cv::Mat parts(480, 640, CV_8U, cv::Scalar(0));
    for (int i = 0; i < 2; ++i) {
        const int y = i == 0 ? 120 : 340, r = i == 0 ? 50 : 40;
        cv::circle(parts, cv::Point(110, y), r + 3, cv::Scalar(255), cv::FILLED);
        cv::rectangle(parts, cv::Rect(237, y - r - 3, 2 * r + 46, 2 * r + 6), cv::Scalar(255),
                      cv::FILLED);
        cv::circle(parts, cv::Point(520, y), r + 3, cv::Scalar(255), cv::FILLED);
        cv::circle(parts, cv::Point(520, y), r / 3 - 3, cv::Scalar(0), cv::FILLED);
    }
    return parts == 0;
}

// Dark parts (60) on a light belt (200) with what is brighter than the belt but no part:
// a soft highlight over one part's end, partly clipped, open to the belt; a light print inside
// another; a soft patch of light on the belt; noise.
cv::Mat darkPartsWithLight(unsigned seed) {
    cv::Mat img(480, 640, CV_32F, cv::Scalar(200));
    cv::rectangle(img, cv::Rect(60, 60, 240, 60), cv::Scalar(60), cv::FILLED);
    cv::rectangle(img, cv::Rect(360, 60, 200, 120), cv::Scalar(60), cv::FILLED);
    cv::rectangle(img, cv::Rect(400, 90, 100, 50), cv::Scalar(230), cv::FILLED);  // the print
    cv::rectangle(img, cv::Rect(80, 300, 160, 100), cv::Scalar(60), cv::FILLED);
    cv::GaussianBlur(img, img, cv::Size(0, 0), 1.0);
    for (int y = 0; y < img.rows; ++y)
        for (int x = 0; x < img.cols; ++x) {
            const double end = std::hypot(x - 290, y - 90), patch = std::hypot(x - 450, y - 360);
            img.at<float>(y, x) +=
                static_cast<float>(300 * std::exp(-end * end / (2 * 30 * 30)) +
                                   60 * std::exp(-patch * patch / (2 * 50 * 50)));
        }
    return noisy8(img, 2.0, seed);  // saturates: the highlight's core clips at 255
}

std::vector<cv::Rect> windows(const cv::Size& size) {
    std::vector<cv::Rect> out = {cv::Rect(0, 0, size.width, size.height), cv::Rect(0, 0, 1, 1),
                                 cv::Rect(size.width - 1, size.height - 1, 1, 1)};
    std::mt19937 rng(11);
    for (int i = 0; i < 40; ++i) {
        const int w = 1 + static_cast<int>(rng() % 300), h = 1 + static_cast<int>(rng() % 300);
        const cv::Rect want(static_cast<int>(rng() % size.width) - w / 2,
                            static_cast<int>(rng() % size.height) - h / 2, w, h);
        const cv::Rect r = want & cv::Rect(0, 0, size.width, size.height);  // border-clipped
        if (!r.empty()) out.push_back(r);
    }
    return out;
}
}  // namespace

class SegmenterTest : public QObject {
    Q_OBJECT
  private slots:
    void windowMask_equalsFrameMask_data() {
        QTest::addColumn<double>("belt");
        QTest::addColumn<double>("part");
        QTest::addColumn<double>("gradient");
        QTest::addColumn<bool>("reference");
        QTest::newRow("dark on bright, reference") << 200.0 << 60.0 << 0.0 << true;
        QTest::newRow("dark on bright, gradient, polynomial") << 200.0 << 60.0 << 0.25 << false;
        QTest::newRow("bright on dark, gradient, reference") << 50.0 << 190.0 << 0.2 << true;
        QTest::newRow("bright on dark, polynomial") << 50.0 << 190.0 << 0.0 << false;
        QTest::newRow("low contrast, polynomial") << 150.0 << 120.0 << 0.1 << false;
    }
    void windowMask_equalsFrameMask() {
        QFETCH(double, belt);
        QFETCH(double, part);
        QFETCH(double, gradient);
        QFETCH(bool, reference);
        const cv::Mat frame = synthetic(belt, part, gradient, 1);
        Segmenter segmenter;
        if (reference) segmenter.setReference(synthetic(belt, part, gradient, 2, true));
        const Segmentation whole = segmenter.segment(frame);
        QVERIFY(cv::countNonZero(whole.mask) > 0);
        QVERIFY(!whole.belt_doubtful);
        const BeltModel model = segmenter.fitBelt(frame);
        QCOMPARE(model.polarity, whole.polarity);
        QCOMPARE(model.part_contrast, whole.part_contrast);
        for (const cv::Rect& w : windows(frame.size())) {
            const cv::Mat m = segmenter.maskInWindow(frame, model, w);
            QCOMPARE(m.size(), w.size());
            cv::Mat differ;
            cv::compare(m, whole.mask(w), differ, cv::CMP_NE);
            QVERIFY2(cv::countNonZero(differ) == 0,
                     qPrintable(QString("window %1x%2 at (%3, %4): %5 pixels differ")
                                    .arg(w.width)
                                    .arg(w.height)
                                    .arg(w.x)
                                    .arg(w.y)
                                    .arg(cv::countNonZero(differ))));
            cv::Mat levels;
            const cv::Mat again = segmenter.maskInWindow(frame, model, w, &levels);
            QCOMPARE(cv::countNonZero(again != m), 0);
            QCOMPARE(levels.type(), CV_32FC1);
            QCOMPARE(cv::norm(levels, whole.normalized(w), cv::NORM_INF), 0.0);
        }
    }

    // Regression (issue 6): a window cut by the border, mostly covered by a part, segmented on
    // its own. The belt level locks onto the part; the result must be flagged.
    void mostlyPartInput_isFlagged_notSilentlyEmpty_regression_issue6() {
        const cv::Mat frame = synthetic(200, 60, 0.0, 3);
        const cv::Mat empty = synthetic(200, 60, 0.0, 4, true);
        const cv::Rect mostly_part(0, 320, 190, 180);  // inside the 200 x 160 part, rim of belt
        const cv::Rect all_part(10, 340, 150, 130);    // wholly inside it
        for (const cv::Rect& r : {mostly_part, all_part}) {
            Segmenter with_reference;
            with_reference.setReference(empty(r).clone());
            const Segmentation s = with_reference.segment(frame(r).clone());
            QVERIFY2(s.belt_doubtful, qPrintable(QString("%1x%2").arg(r.width).arg(r.height)));
            QVERIFY(!s.belt_doubt.empty());
            QVERIFY(with_reference.fitBelt(frame(r).clone()).belt_doubtful);
        }
        // Without a reference, the parts' known polarity gives it away where some belt shows.
        SegmenterSettings dark_parts;
        dark_parts.expected_polarity = -1;
        const Segmentation s = Segmenter(dark_parts).segment(frame(mostly_part).clone());
        QVERIFY(s.belt_doubtful);
        // The whole frame, mostly belt, is not doubted, with or without the reference.
        Segmenter whole;
        QVERIFY(!Segmenter(dark_parts).segment(frame).belt_doubtful);
        whole.setReference(empty);
        QVERIFY(!whole.segment(frame).belt_doubtful);
        QVERIFY(!whole.segment(empty).belt_doubtful);  // an empty belt is no doubt either
        QCOMPARE(cv::countNonZero(whole.segment(empty).mask), 0);
    }

    // The share of the belt the camera clipped: none on a well exposed belt; the bright half of
    // an overexposed one (a gradient from 230 to 280 grey clips where it passes 250).
    void clippedBelt_isMeasured() {
        const Segmenter segmenter;
        const Segmentation fine = segmenter.segment(synthetic(180, 60, 0.2, 3));
        QCOMPARE(fine.belt_clipped_fraction, 0.0);
        const Segmentation over = segmenter.segment(synthetic(255, 60, 0.1, 3));
        QVERIFY2(over.belt_clipped_fraction > 0.45 && over.belt_clipped_fraction < 0.75,
                 qPrintable(QString::number(over.belt_clipped_fraction)));
        // Inside a region of interest on the dark side only, nothing is clipped.
        cv::Mat roi = cv::Mat::zeros(512, 640, CV_8U);
        roi(cv::Rect(0, 0, 200, 512)).setTo(255);
        const Segmentation left = segmenter.segment(synthetic(255, 60, 0.1, 3), roi);
        QVERIFY2(left.belt_clipped_fraction < 0.01,
                 qPrintable(QString::number(left.belt_clipped_fraction)));
    }

    // The edge share says how much of a part a pixel the mask calls belt may hold: a pixel
    // covered by that share or more is part (to 3 sigma of noise). On a clean frame it is at
    // most a little over the 30% cap (a clean belt: the noise a quantised image hides from the
    // robust sigma included); on a noisy low-contrast one the noise floor sets the threshold, and
    // a pixel 40% covered -- part by the cap's rule -- is often called belt.
    void edgeShare_boundsWhatTheMaskCallsBelt() {
        const Segmenter segmenter;
        std::vector<double> coverages;  // 5% .. 95%, one column each
        for (int c = 5; c <= 95; ++c) coverages.push_back(c / 100.0);
        for (double sigma : {0.5, 2.5}) {
            const cv::Mat frame = edgeStrips(coverages, sigma, 11);
            const Segmentation seg = segmenter.segment(frame);
            const double share = seg.edge_share;
            QCOMPARE(share, maskEdgeShare(segmenter.fitBelt(frame)));
            for (size_t i = 0; i < coverages.size(); ++i) {
                if (coverages[i] < share) continue;
                QVERIFY2(partShareOfStrip(seg, int(i)) >= 0.98,
                         qPrintable(QString("sigma %1: share %2, a pixel %3 covered is part %4")
                                        .arg(sigma)
                                        .arg(share)
                                        .arg(coverages[i])
                                        .arg(partShareOfStrip(seg, int(i)))));
            }
            if (sigma < 1) {
                QVERIFY2(share < 0.4, qPrintable(QString::number(share)));
            } else {
                QVERIFY2(share > 0.5 && share < 0.75, qPrintable(QString::number(share)));
                QVERIFY2(partShareOfStrip(seg, 40 - 5) < 0.9,
                         qPrintable(QString::number(partShareOfStrip(seg, 40 - 5))));
            }
        }
        // Nothing stands out of an empty belt: the share is unknown, so the worst.
        QCOMPARE(segmenter.segment(synthetic(150, 60, 0.1, 4, true)).edge_share, 1.0);
    }

    // Parts darker and lighter than the belt in one frame: with the classes' area given, the mask
    // holds both, each at its own level, window masks still equal the frame's; without it, the
    // side the fewer pixels take is belt, as before.
    void bothPolarities_bothForeground_eachAtItsLevel() {
        const cv::Mat frame = bothPolarities(3);
        const Segmentation one = Segmenter().segment(frame);
        QVERIFY(!one.two_sided);
        QCOMPARE(one.polarity, -1);
        QCOMPARE(cv::countNonZero(one.mask & insideOfParts(1)), 0);
        // Told the parts are the lighter ones (an operator pointed at one), it takes those.
        const Segmentation light = Segmenter().withPolarity(1).segment(frame);
        QCOMPARE(light.polarity, 1);
        QCOMPARE(cv::countNonZero(light.mask & insideOfParts(1)),
                 cv::countNonZero(insideOfParts(1)));
        QCOMPARE(cv::countNonZero(light.mask & insideOfParts(0)), 0);

        SegmenterSettings settings;
        settings.min_part_area_px = 0.5 * CV_PI * 40 * 40;  // half the smaller disc
        const Segmenter segmenter(settings);
        const Segmentation both = segmenter.segment(frame);
        QVERIFY(both.two_sided);
        for (int side = 0; side < 2; ++side) {
            const cv::Mat inside = insideOfParts(side);
            QCOMPARE(cv::countNonZero(both.mask & inside), cv::countNonZero(inside));
            double lo = 0, hi = 0;
            cv::minMaxLoc(both.normalized, &lo, &hi, nullptr, nullptr, inside);
            QVERIFY2(lo > 0.8 && hi < 1.25,
                     qPrintable(QString("side %1: levels %2 .. %3").arg(side).arg(lo).arg(hi)));
        }
        QCOMPARE(cv::countNonZero(both.mask & beltOfBothPolarities()), 0);
        const BeltModel model = segmenter.fitBelt(frame);
        QVERIFY(model.two_sided);
        QCOMPARE(both.edge_share, maskEdgeShare(model));
        for (const cv::Rect& w : windows(frame.size())) {
            cv::Mat levels;
            const cv::Mat m = segmenter.maskInWindow(frame, model, w, &levels);
            QCOMPARE(cv::countNonZero(m != both.mask(w)), 0);
            QCOMPARE(cv::norm(levels, both.normalized(w), cv::NORM_INF), 0.0);
        }
    }

    // A faint part (a light grey one among black ones, a fifth of their contrast), one touching a
    // black part: with the classes' area given, both are foreground to the last pixel and the
    // frame's faintest contrast is theirs; without, their insides are belt.
    void faintParts_foreground_withTheirContrast() {
        cv::Mat img(480, 640, CV_32F, cv::Scalar(200));
        cv::rectangle(img, cv::Rect(40, 40, 160, 90), cv::Scalar(50), cv::FILLED);
        cv::rectangle(img, cv::Rect(40, 300, 160, 90), cv::Scalar(50), cv::FILLED);
        cv::rectangle(img, cv::Rect(360, 40, 160, 90), cv::Scalar(170), cv::FILLED);   // alone
        cv::rectangle(img, cv::Rect(200, 300, 160, 90), cv::Scalar(170), cv::FILLED);  // touching
        cv::GaussianBlur(img, img, cv::Size(0, 0), 1.0);
        const cv::Mat frame = noisy8(img, 2.0, 9);
        cv::Mat faint(frame.size(), CV_8U, cv::Scalar(0));
        cv::rectangle(faint, cv::Rect(363, 43, 154, 84), cv::Scalar(255), cv::FILLED);
        cv::rectangle(faint, cv::Rect(203, 303, 154, 84), cv::Scalar(255), cv::FILLED);

        const Segmentation one = Segmenter().segment(frame);
        QVERIFY(cv::countNonZero(one.mask & faint) < cv::countNonZero(faint) / 2);
        QCOMPARE(one.faintest_contrast, one.part_contrast);
        SegmenterSettings settings;
        settings.min_part_area_px = 0.5 * 160 * 90;
        const Segmentation seg = Segmenter(settings).segment(frame);
        QCOMPARE(cv::countNonZero(seg.mask & faint), cv::countNonZero(faint));
        QVERIFY(!seg.two_sided);
        QVERIFY2(std::abs(seg.faintest_contrast - 0.15) < 0.02,
                 qPrintable(QString::number(seg.faintest_contrast)));
        QVERIFY2(std::abs(seg.part_contrast - 0.75) < 0.02,
                 qPrintable(QString::number(seg.part_contrast)));
    }

    // What is lighter than the belt on a frame of dark parts but is no part -- a soft highlight
    // over a part's end (clipped at its core, open to the belt), a light print inside a part, a
    // soft patch of light on the belt -- leaves the frame one-sided.
    void lightThatIsNoPart_leavesOnePolarity() {
        SegmenterSettings settings;
        settings.min_part_area_px = 0.5 * 100 * 50;
        const Segmentation seg = Segmenter(settings).segment(darkPartsWithLight(4));
        QCOMPARE(seg.polarity, -1);
        QVERIFY(!seg.two_sided);
    }

    void maskInWindow_badArguments_throw() {
        const cv::Mat frame = synthetic(200, 60, 0.0, 5);
        const Segmenter segmenter;
        const BeltModel model = segmenter.fitBelt(frame);
        QVERIFY_EXCEPTION_THROWN(segmenter.maskInWindow(frame, model, cv::Rect(-1, 0, 10, 10)),
                                 std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(segmenter.maskInWindow(frame, model, cv::Rect(0, 0, 0, 10)),
                                 std::invalid_argument);
        cv::Mat half;
        cv::resize(frame, half, cv::Size(frame.cols / 2, frame.rows / 2));
        QVERIFY_EXCEPTION_THROWN(segmenter.maskInWindow(half, model, cv::Rect(0, 0, 10, 10)),
                                 std::invalid_argument);
        SegmenterSettings bad;
        bad.expected_polarity = 2;
        QVERIFY_EXCEPTION_THROWN(Segmenter{bad}, std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(segmenter.withPolarity(-2), std::invalid_argument);
    }
};

QTEST_GUILESS_MAIN(SegmenterTest)
#include "SegmenterTest.moc"

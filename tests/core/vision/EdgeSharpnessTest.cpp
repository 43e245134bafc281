// EdgeSharpness: the slope of the parts' weaker edges, read where the mask changes, and the edge
// thresholds that follow it down when the image is blurred.
#include <QtTest>
#include <opencv2/imgproc.hpp>

#include "vision/EdgeSharpness.h"

using namespace visguide;

namespace {

struct Measured {
    cv::Mat grey, gx, gy, mask;
};

// Dark discs (grey 60) on a belt of grey `belt`, blurred by a box of `blur` px, the mask the
// discs' true outline.
Measured discs(int blur, int belt = 200) {
    Measured m;
    m.grey = cv::Mat(240, 320, CV_8U, cv::Scalar(belt));
    m.mask = cv::Mat::zeros(m.grey.size(), CV_8U);
    for (const cv::Point c : {cv::Point(80, 80), cv::Point(220, 90), cv::Point(150, 180)}) {
        cv::circle(m.grey, c, 40, cv::Scalar(60), cv::FILLED);
        cv::circle(m.mask, c, 40, cv::Scalar(255), cv::FILLED);
    }
    if (blur > 1) cv::blur(m.grey, m.grey, {blur, blur});
    cv::Sobel(m.grey, m.gx, CV_16S, 1, 0, 3);
    cv::Sobel(m.grey, m.gy, CV_16S, 0, 1, 3);
    return m;
}

double weakSlope(const Measured& m) { return weakEdgeSlope(m.grey, m.gx, m.gy, m.mask); }

}  // namespace

class EdgeSharpnessTest : public QObject {
    Q_OBJECT

  private slots:
    // A step of 140 grey levels spread by a box of b px has a slope of 140 / b.
    void weakEdgeSlope_followsTheBlur_data() {
        QTest::addColumn<int>("blur");
        QTest::newRow("5 px") << 5;
        QTest::newRow("9 px") << 9;
        QTest::newRow("15 px") << 15;
    }
    void weakEdgeSlope_followsTheBlur() {
        QFETCH(int, blur);
        const double slope = weakSlope(discs(blur));
        QVERIFY2(std::abs(slope - 140.0 / blur) < 0.15 * 140.0 / blur,
                 qPrintable(QString::number(slope)));
    }

    // Motion along the rows blurs only the edges met scanning them: long lying bars (sharp
    // along their length) and one upright bar, blurred by 11 px along the rows, read the blurred
    // slope, not the sharp majority's.
    void weakEdgeSlope_motionAlongRows_readsTheBlurredDirection() {
        Measured m;
        m.grey = cv::Mat(240, 320, CV_8U, cv::Scalar(200));
        m.mask = cv::Mat::zeros(m.grey.size(), CV_8U);
        for (const cv::Rect r :
             {cv::Rect(20, 20, 280, 16), cv::Rect(20, 60, 280, 16), cv::Rect(20, 100, 280, 16),
              cv::Rect(20, 140, 280, 16), cv::Rect(150, 170, 16, 60)}) {
            m.grey(r).setTo(60);
            m.mask(r).setTo(255);
        }
        cv::blur(m.grey, m.grey, {11, 1});
        cv::Sobel(m.grey, m.gx, CV_16S, 1, 0, 3);
        cv::Sobel(m.grey, m.gy, CV_16S, 0, 1, 3);
        const double slope = weakSlope(m);
        QVERIFY2(std::abs(slope - 140.0 / 11) < 0.15 * 140.0 / 11,
                 qPrintable(QString::number(slope)));
    }

    void weakEdgeSlope_sharpEdges_steeperThanAnyBlur() { QVERIFY(weakSlope(discs(1)) > 60); }

    // A belt the camera clipped, and a mask boundary over it (a highlight run into the belt):
    // those crossings lie on no edge and are not counted.
    void weakEdgeSlope_ignoresCrossingsWhereBothSidesAreClipped() {
        Measured m = discs(5, 255);
        cv::rectangle(m.mask, cv::Rect(5, 2, 310, 30), cv::Scalar(255), cv::FILLED);
        QVERIFY(std::abs(weakSlope(m) - 195.0 / 5) < 0.15 * 195.0 / 5);
    }

    void weakEdgeSlope_tooFewCrossings_zero() {
        Measured m = discs(5);
        m.mask.setTo(0);
        m.mask.at<uchar>(10, 10) = 255;
        QCOMPARE(weakSlope(m), 0.0);
    }

    // Sharp edges keep the usual shares of the contrast; blurred ones bring the thresholds below
    // their slope, never below the floors.
    void edgeThresholds_sharpUnchanged_blurredFollowed_floored() {
        const EdgeThresholds sharp = edgeThresholds(140, 100);
        QCOMPARE(sharp.level1, 0.15f * 140);
        QCOMPARE(sharp.refine, 0.1f * 140);
        QCOMPARE(sharp.other_levels, 0.15f * 140);
        const EdgeThresholds blurred = edgeThresholds(140, 20);
        QVERIFY(blurred.level1 < 20 && blurred.refine < 10);
        QCOMPARE(blurred.other_levels, 0.15f * 140);
        const EdgeThresholds flat = edgeThresholds(140, 0.5);
        QCOMPARE(flat.level1, 0.05f * 140);
        QCOMPARE(flat.refine, 0.04f * 140);
        const EdgeThresholds unknown = edgeThresholds(140, 0);
        QCOMPARE(unknown.level1, 0.15f * 140);
    }
};

QTEST_GUILESS_MAIN(EdgeSharpnessTest)
#include "EdgeSharpnessTest.moc"

// RegionOfInterest (issue 10): the polygon's mask against an independent point-in-polygon count,
// rectangles as exactly their cv::Rect's pixels, parse/print round trips, and every bad input
// refused with one line that says why.
#include <QtTest>
#include <opencv2/imgproc.hpp>

#include "camera/RegionOfInterest.h"

using namespace visguide;

Q_DECLARE_METATYPE(std::string)

namespace {

QString errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::invalid_argument& e) {
        return QString::fromStdString(e.what());
    }
    return QString();
}

// Signed distance of each pixel centre to the polygon (positive inside) by cv::pointPolygonTest,
// independent of fillPoly.
cv::Mat signedDistances(const std::vector<cv::Point2d>& poly, int w, int h) {
    std::vector<cv::Point2f> contour;
    for (const auto& p : poly) contour.emplace_back(float(p.x), float(p.y));
    cv::Mat d(h, w, CV_64FC1);
    for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u)
            d.at<double>(v, u) =
                cv::pointPolygonTest(contour, cv::Point2f(float(u), float(v)), true);
    return d;
}

}  // namespace

class RegionOfInterestTest : public QObject {
    Q_OBJECT

  private slots:
    void wholeImage_maskIsAllInside() {
        const RegionOfInterest roi;
        QVERIFY(roi.isWholeImage());
        const cv::Mat m = roi.mask(17, 9);
        QCOMPARE(m.type(), CV_8UC1);
        QCOMPARE(m.cols, 17);
        QCOMPARE(m.rows, 9);
        QCOMPARE(cv::countNonZero(m), 17 * 9);
        QCOMPARE(QString::fromStdString(roi.toString()), QString());
    }

    void rectangle_maskIsExactlyTheRectsPixels_data() {
        QTest::addColumn<int>("x");
        QTest::addColumn<int>("y");
        QTest::addColumn<int>("w");
        QTest::addColumn<int>("h");
        QTest::newRow("inside") << 3 << 4 << 10 << 6;
        QTest::newRow("at the origin") << 0 << 0 << 5 << 5;
        QTest::newRow("to the far corner") << 20 << 10 << 20 << 20;
        QTest::newRow("one column") << 7 << 2 << 1 << 9;
        QTest::newRow("one row") << 2 << 7 << 9 << 1;
        QTest::newRow("one pixel") << 5 << 5 << 1 << 1;
        QTest::newRow("beyond the image") << -5 << -3 << 60 << 50;
        QTest::newRow("whole image") << 0 << 0 << 40 << 30;
    }
    void rectangle_maskIsExactlyTheRectsPixels() {
        QFETCH(int, x);
        QFETCH(int, y);
        QFETCH(int, w);
        QFETCH(int, h);
        const int W = 40, H = 30;
        const RegionOfInterest roi = RegionOfInterest::rectangle(x, y, w, h);
        cv::Mat expected(H, W, CV_8UC1, cv::Scalar(0));
        expected(cv::Rect(x, y, w, h) & cv::Rect(0, 0, W, H)).setTo(255);
        const cv::Mat m = roi.mask(W, H);
        QCOMPARE(cv::countNonZero(m != expected), 0);
        // The text form gives the same region.
        const RegionOfInterest parsed =
            RegionOfInterest::parseRectangle(std::to_string(x) + "," + std::to_string(y) + "," +
                                             std::to_string(w) + "," + std::to_string(h));
        QVERIFY(parsed == roi);
    }

    void polygon_maskHoldsTheInsideAndTheOutline_data() {
        QTest::addColumn<std::string>("text");
        QTest::newRow("triangle") << std::string("2,2,37,5,12,27");
        QTest::newRow("concave L") << std::string("1,1,30,1,30,8,9,8,9,28,1,28");
        QTest::newRow("clockwise quad") << std::string("5,5,5,25,35,20,30,3");
        QTest::newRow("sub-pixel vertices") << std::string("2.5,3.25,33.75,1.5,36.1,26.9,4.4,22.2");
        QTest::newRow("closed ring") << std::string("3,3,30,4,20,25,3,3");
    }
    void polygon_maskHoldsTheInsideAndTheOutline() {
        QFETCH(std::string, text);
        const RegionOfInterest roi = RegionOfInterest::parsePolygon(text);
        const cv::Mat m = roi.mask(40, 30);
        // Every pixel centre inside or on the polygon is in the mask; fillPoly adds the pixels
        // its outline passes through, none further than 0.6 px outside (0.554 px measured).
        const cv::Mat inside = signedDistances(roi.polygon(), 40, 30);
        int extra = 0;
        for (int v = 0; v < m.rows; ++v)
            for (int u = 0; u < m.cols; ++u) {
                const double d = inside.at<double>(v, u);
                if (d >= -1e-9)
                    QVERIFY2(m.at<uchar>(v, u),
                             qPrintable(QString("(%1, %2) missing").arg(u).arg(v)));
                if (m.at<uchar>(v, u) && d < -1e-9) {
                    ++extra;
                    QVERIFY2(
                        d > -0.6,
                        qPrintable(QString("(%1, %2) is %3 px outside").arg(u).arg(v).arg(-d)));
                }
            }
        if (text == "1,1,30,1,30,8,9,8,9,28,1,28") QCOMPARE(extra, 0);  // axis-aligned: exact
        QVERIFY(cv::countNonZero(m) > 0);
        // Round trip through the text form.
        QVERIFY(RegionOfInterest::parsePolygon(roi.toString()) == roi);
    }

    void closedRing_dropsTheRepeatedVertex() {
        const RegionOfInterest roi = RegionOfInterest::parsePolygon("3,3,30,4,20,25,3,3");
        QCOMPARE(roi.polygon().size(), size_t{3});
    }

    void area_isTheShoelaceArea() {
        QCOMPARE(RegionOfInterest::parsePolygon("0,0,10,0,10,5,0,5").area(), 50.0);
        QCOMPARE(RegionOfInterest::parsePolygon("0,0,0,5,10,5,10,0").area(), 50.0);
        QCOMPARE(RegionOfInterest::rectangle(0, 0, 11, 6).area(), 50.0);  // between pixel centres
    }

    void badText_isRefusedWithTheReason_data() {
        QTest::addColumn<bool>("rectangle");
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("fragment");
        QTest::newRow("rect: three numbers") << true << "1,2,3"
                                             << "expected 4 numbers, got 3";
        QTest::newRow("rect: five numbers") << true << "1,2,3,4,5"
                                            << "expected 4 numbers, got 5";
        QTest::newRow("rect: word") << true << "1,2,wide,4"
                                    << "'wide' is not a finite number";
        QTest::newRow("rect: empty cell") << true << "1,,3,4"
                                          << "number 2 is missing";
        QTest::newRow("rect: fraction") << true << "1,2,3.5,4"
                                        << "whole numbers";
        QTest::newRow("rect: zero width") << true << "1,2,0,4"
                                          << "the rectangle is empty";
        QTest::newRow("rect: negative height") << true << "1,2,4,-3"
                                               << "the rectangle is empty";
        QTest::newRow("rect: nan") << true << "1,2,nan,4"
                                   << "'nan' is not a finite number";
        QTest::newRow("rect: empty text") << true << ""
                                          << "number 1 is missing";
        QTest::newRow("poly: two vertices") << false << "0,0,10,10"
                                            << "at least 3 vertices, got 2";
        QTest::newRow("poly: odd count") << false << "0,0,10,10,5"
                                         << "do not make U,V pairs";
        QTest::newRow("poly: word") << false << "0,0,10,x,5,5"
                                    << "'x' is not a finite number";
        QTest::newRow("poly: inf") << false << "0,0,10,inf,5,5"
                                   << "'inf' is not a finite number";
        QTest::newRow("poly: huge") << false << "0,0,1e9,0,5,5"
                                    << "beyond +-1e6";
        QTest::newRow("poly: collinear") << false << "0,0,5,5,10,10"
                                         << "the polygon is empty";
        QTest::newRow("poly: repeated vertex") << false << "0,0,10,0,10,0,0,10"
                                               << "vertices 2 and 3 are the same point";
        QTest::newRow("poly: bow tie") << false << "0,0,10,10,10,0,0,10"
                                       << "cross";
        QTest::newRow("poly: folds back") << false << "0,0,10,0,5,0,5,8"
                                          << "folds back";
        QTest::newRow("poly: touches itself") << false << "0,0,20,0,20,20,10,0,0,20"
                                              << "cross";
        QTest::newRow("poly: one point thrice") << false << "3,3,3,3,3,3"
                                                << "at least 3 vertices";
    }
    void badText_isRefusedWithTheReason() {
        QFETCH(bool, rectangle);
        QFETCH(QString, text);
        QFETCH(QString, fragment);
        const std::string t = text.toStdString();
        const QString err = errorOf([&] {
            if (rectangle)
                RegionOfInterest::parseRectangle(t);
            else
                RegionOfInterest::parsePolygon(t);
        });
        QVERIFY2(err.contains(fragment), qPrintable(err));
        QVERIFY2(!err.contains('\n'), qPrintable(err));
        QVERIFY2(err.startsWith("region of interest"), qPrintable(err));
    }

    void requireInside_namesTheVertexOutside() {
        const RegionOfInterest inside = RegionOfInterest::rectangle(0, 0, 64, 48);
        QVERIFY(errorOf([&] { inside.requireInside(64, 48); }).isEmpty());
        QVERIFY(errorOf([&] { RegionOfInterest().requireInside(64, 48); }).isEmpty());
        QVERIFY(errorOf([&] {
                    RegionOfInterest::rectangle(63, 47, 1, 1).requireInside(64, 48);
                }).isEmpty());
        const QString err = errorOf([&] { inside.requireInside(63, 48); });
        QVERIFY2(err.contains("vertex 2 (63, 0) is outside the 63x48 image"), qPrintable(err));
        const QString neg = errorOf(
            [&] { RegionOfInterest::parsePolygon("5,5,-1,20,30,30").requireInside(64, 48); });
        QVERIFY2(neg.contains("vertex 2 (-1, 20)"), qPrintable(neg));
    }

    void mask_ofNoImage_isRefused() {
        QVERIFY(errorOf([] { RegionOfInterest().mask(0, 10); }).contains("no mask"));
    }
};

QTEST_GUILESS_MAIN(RegionOfInterestTest)
#include "RegionOfInterestTest.moc"

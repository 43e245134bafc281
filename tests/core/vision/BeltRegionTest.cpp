// BeltRegion (vision/BeltRegion): without a configured region of interest, a view that shows a
// table and the room around it is searched on the table only; a view that the belt fills (with a
// lighting gradient, vignetting, one large part, parts cut by the border) is searched whole.
#include <QtTest>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vision/BeltRegion.h"
#include "vision/ObjectFinder.h"
#include "vision/ShapeModel.h"

using namespace visguide;

namespace {

cv::Mat withNoise(const cv::Mat& img32, double sigma, int seed) {
    cv::Mat noise(img32.size(), CV_32F);
    cv::RNG rng(static_cast<uint64_t>(seed));
    rng.fill(noise, cv::RNG::NORMAL, 0, sigma);
    cv::Mat out;
    cv::Mat(img32 + noise).convertTo(out, CV_8U);
    return out;
}

// A belt of grey `belt` with a horizontal gradient of +-`gradient` and vignetting of
// `vignetting` at the corners, filling a 640x480 view.
cv::Mat belt(double level, double gradient, double vignetting) {
    cv::Mat img(480, 640, CV_32F);
    for (int y = 0; y < img.rows; ++y)
        for (int x = 0; x < img.cols; ++x) {
            const double r2 = (std::pow(x - 320.0, 2) + std::pow(y - 240.0, 2)) / (400.0 * 400.0);
            img.at<float>(y, x) = static_cast<float>(level * (1 + gradient * (x / 320.0 - 1)) *
                                                     (1 - vignetting * r2));
        }
    return img;
}

void darkParts(cv::Mat& img32, double grey) {
    cv::rectangle(img32, cv::Rect(180, 150, 90, 30), cv::Scalar(grey), cv::FILLED);
    cv::circle(img32, cv::Point(400, 260), 35, cv::Scalar(grey), cv::FILLED);
    cv::rectangle(img32, cv::Rect(250, 320, 40, 70), cv::Scalar(grey), cv::FILLED);
}

std::string photo(const char* path) { return std::ifstream(path).good() ? path : ""; }

}  // namespace

class BeltRegionTest : public QObject {
    Q_OBJECT
  private slots:
    void table_inADarkRoom_isTheRegion() {
        cv::Mat img = belt(25, 0, 0);
        const cv::Rect table(100, 60, 440, 360);
        cv::Mat lit = belt(210, 0.15, 0);
        lit(table).copyTo(img(table));
        darkParts(img, 30);
        const cv::Mat grey = withNoise(img, 2, 1);
        const cv::Mat region = findBeltRegion(grey);
        QVERIFY2(!region.empty(), "the table was not found");
        QCOMPARE(cv::countNonZero(region(table)), cv::countNonZero(region));  // inside the table
        cv::Rect inner(table.x + 16, table.y + 16, table.width - 32, table.height - 32);
        QCOMPARE(cv::countNonZero(region(inner)), inner.area());  // and all of it, but its edge
    }

    // A belt crossing the view (rows 140-360 of 480) with what lies beyond it above and below:
    // brighter than the belt (light rails, a lit floor) with darker parts on it, or darker with
    // lighter parts. Two grey classes put the belt with the parts or with the surroundings; the
    // middle one of three is the belt. It is the region, and a part trained on a belt alone is
    // found on it three times (none before: the belt model took the surroundings for the belt).
    void beltAcrossTheView_surroundingsBeyondIt_data() {
        QTest::addColumn<double>("beyond");
        QTest::addColumn<double>("part");
        QTest::newRow("lighter beyond, darker parts") << 235.0 << 50.0;
        QTest::newRow("darker beyond, lighter parts") << 20.0 << 235.0;
    }
    void beltAcrossTheView_surroundingsBeyondIt() {
        QFETCH(double, beyond);
        QFETCH(double, part);
        auto plate = [&](cv::Mat& img, cv::Point2d c, double deg) {
            const cv::RotatedRect r(cv::Point2f(float(c.x), float(c.y)), cv::Size2f(120, 46),
                                    float(deg));
            cv::Point2f v[4];
            r.points(v);
            std::vector<cv::Point> poly;
            for (const cv::Point2f& p : v) poly.push_back(cv::Point(cvRound(p.x), cvRound(p.y)));
            cv::fillConvexPoly(img, poly, cv::Scalar(part), cv::LINE_AA);
            const cv::Point2d hole(c.x + 35 * std::cos(deg * CV_PI / 180),
                                   c.y + 35 * std::sin(deg * CV_PI / 180));
            cv::circle(img, cv::Point(cvRound(hole.x), cvRound(hole.y)), 9, cv::Scalar(150),
                       cv::FILLED, cv::LINE_AA);
        };
        cv::Mat one = belt(150, 0, 0);
        plate(one, {320, 240}, 10);
        const ShapeModel m =
            ShapeModel::train("PLATE", withNoise(one, 2, 5), Segmenter(), TrainingSelection{});
        cv::Mat img = belt(150, 0, 0);
        img(cv::Rect(0, 0, 640, 140)).setTo(beyond);
        img(cv::Rect(0, 360, 640, 120)).setTo(beyond);
        plate(img, {150, 240}, 30);
        plate(img, {450, 250}, -20);
        plate(img, {300, 265}, 170);
        const cv::Mat grey = withNoise(img, 2, 6);
        const cv::Mat region = findBeltRegion(grey);
        QVERIFY2(!region.empty(), "the belt was not found");
        QCOMPARE(cv::countNonZero(region(cv::Rect(0, 0, 640, 140))), 0);
        QCOMPARE(cv::countNonZero(region(cv::Rect(0, 360, 640, 120))), 0);
        QVERIFY(cv::countNonZero(region(cv::Rect(16, 156, 608, 188))) == 608 * 188);
        ObjectFinder finder;
        finder.addModel(m);
        const FindResult r = finder.find(grey);
        QCOMPARE(r.instances.size(), std::size_t(3));
    }

    void beltFillingTheView_data() {
        QTest::addColumn<double>("gradient");
        QTest::addColumn<double>("vignetting");
        QTest::addColumn<bool>("large_part");
        QTest::newRow("flat") << 0.0 << 0.0 << false;
        QTest::newRow("gradient +-30%") << 0.3 << 0.0 << false;
        QTest::newRow("vignetting 40%") << 0.0 << 0.4 << false;
        QTest::newRow("gradient and vignetting") << 0.3 << 0.4 << false;
        QTest::newRow("one part of half the view") << 0.0 << 0.0 << true;
    }
    void beltFillingTheView() {
        QFETCH(double, gradient);
        QFETCH(double, vignetting);
        QFETCH(bool, large_part);
        cv::Mat img = belt(190, gradient, vignetting);
        darkParts(img, 40);
        cv::rectangle(img, cv::Rect(600, 200, 80, 50), cv::Scalar(40), cv::FILLED);  // cut
        if (large_part) cv::rectangle(img, cv::Rect(110, 90, 420, 300), cv::Scalar(40), cv::FILLED);
        QVERIFY(findBeltRegion(withNoise(img, 2, 2)).empty());
    }

    // A belt that fills the view, with a lighting gradient strong enough that the grey classes
    // split it where the gradient crosses the threshold, and parts lying along that line: the
    // bright side is convex, with parts as holes, and has a step along half its edge (the parts'
    // sides), none along the other half. A VisionBench glare scene like this was searched in its
    // bright side only (4 parts of 208 missed) while the median step decided.
    void beltSplitByItsGradient_partsAlongTheSplit_wholeView() {
        cv::Mat img = belt(190, 0.45, 0);  // 104 grey at the left edge, clipped at the right
        darkParts(img, 40);
        const int split = 169;  // where the bright class begins, at 1/8 of the view
        for (int y : {0, 120, 240, 360})
            cv::rectangle(img, cv::Rect(split - 120, y, 120, 70), cv::Scalar(40), cv::FILLED);
        QVERIFY(findBeltRegion(withNoise(img, 2, 2)).empty());
    }

    void realPhotographsOfABelt_wholeView_data() {
        QTest::addColumn<QString>("path");
        QTest::newRow("skimage coins") << "/usr/lib/python3/dist-packages/skimage/data/coins.png";
        QTest::newRow("opencv smarties") << "/usr/share/doc/opencv-doc/examples/data/smarties.png";
    }
    void realPhotographsOfABelt_wholeView() {
        QFETCH(QString, path);
        const cv::Mat grey = cv::imread(path.toStdString(), cv::IMREAD_GRAYSCALE);
        if (grey.empty()) QSKIP("photograph not installed");
        QVERIFY(findBeltRegion(grey).empty());
    }

    // opencv-doc's pca_test1.jpg: the light table, its frame and the room. The region lies in
    // the table that photos/light_table.json's truth was measured in (chosen by eye), covers
    // nearly all of it, and every blade lies inside.
    void lightTable_regionIsTheTable() {
        std::ifstream f(VISGUIDE_SOURCE_DIR "/tests/core/vision/photos/light_table.json");
        QVERIFY(f.good());
        const nlohmann::json truth = nlohmann::json::parse(f);
        const cv::Mat grey = cv::imread(truth["image"].get<std::string>(), cv::IMREAD_GRAYSCALE);
        if (grey.empty()) QSKIP("opencv-doc's pca_test1.jpg is not installed");
        const cv::Mat region = findBeltRegion(grey);
        QVERIFY(!region.empty());
        const auto& r = truth["roi"];
        const cv::Rect table(r[0], r[1], r[2], r[3]);
        const cv::Rect loose =
            cv::Rect(table.x - 8, table.y - 8, table.width + 16, table.height + 16) &
            cv::Rect(0, 0, grey.cols, grey.rows);
        QCOMPARE(cv::countNonZero(region(loose)), cv::countNonZero(region));
        QVERIFY(cv::countNonZero(region(table)) > 0.9 * table.area());
        for (const auto& p : truth["parts"])
            QVERIFY(region.at<uchar>(cv::Point(p["u"].get<int>(), p["v"].get<int>())) > 0);
    }

    // The first case, without any region of interest: trained on one blade, every blade
    // found (before: "no part" at training, none found).
    void lightTable_trainAndFindWithoutRoi() {
        const cv::Mat grey = cv::imread(
            photo("/usr/share/doc/opencv-doc/examples/data/pca_test1.jpg"), cv::IMREAD_GRAYSCALE);
        if (grey.empty()) QSKIP("opencv-doc's pca_test1.jpg is not installed");
        TrainingSelection at;
        at.has_at = true;
        at.at = {430, 240};
        ObjectFinder finder;
        finder.addModel(ShapeModel::train("BLADE", grey, Segmenter(), at));
        const FindResult found = finder.find(grey);
        QCOMPARE(found.instances.size(), size_t(6));
        for (const Instance& in : found.instances) QVERIFY(in.score > 0.78);
    }
};

QTEST_APPLESS_MAIN(BeltRegionTest)
#include "BeltRegionTest.moc"

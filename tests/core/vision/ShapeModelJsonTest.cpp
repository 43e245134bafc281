// ShapeModel::fromJson on crafted model files (issue 12): every model it returns must be safe to
// search with, so the values that crashed or hung locate, teach-grasp and run (interior samples
// outside the radius or at inf / FLT_MAX, a radius of 1 px or 1e30, 40 pyramid levels, "levels"
// that is not an array, a nesting bomb) are refused with a message naming the field, and a
// trained model still round-trips and is found.
#include <QtTest>
#include <cfloat>
#include <functional>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "vision/ModelFootprint.h"
#include "vision/ObjectFinder.h"
#include "vision/ShapeModel.h"

using namespace visguide;
using nlohmann::json;

Q_DECLARE_METATYPE(std::function<void(json&)>)

namespace {

// A dark plate with a hole on a bright belt: asymmetric enough to have an orientation.
cv::Mat plateImage() {
    cv::Mat img(480, 640, CV_8U, cv::Scalar(200));
    const std::vector<cv::Point> outline = {
        {220, 170}, {430, 190}, {440, 300}, {300, 320}, {210, 260}};
    cv::fillPoly(img, std::vector<std::vector<cv::Point>>{outline}, cv::Scalar(60), cv::LINE_AA);
    cv::circle(img, {380, 250}, 22, cv::Scalar(200), cv::FILLED, cv::LINE_AA);
    return img;
}

const std::string& trainedJson() {
    static const std::string text = ShapeModel::train("PLATE", plateImage()).toJson();
    return text;
}

}  // namespace

class ShapeModelJsonTest : public QObject {
    Q_OBJECT

  private slots:
    void trainedModel_roundTripsAndIsFound() {
        const ShapeModel m = ShapeModel::fromJson(trainedJson());
        QCOMPARE(m.name(), std::string("PLATE"));
        QCOMPARE(m.toJson(), trainedJson());
        ObjectFinder finder;
        finder.addModel(m);
        QCOMPARE(finder.find(plateImage()).instances.size(), std::size_t(1));
    }

    // A part whose outline is a circle (a disc with an off-centre hole: its C lies 1.1 px off the
    // outline's centre) is reported at the circle's centre, in its training image and turned
    // anywhere; the reported origin round-trips. A model written before it was stored reports C.
    void nearRoundPart_reportedAtItsOutlinesCentre() {
        auto disc = [](cv::Point2d centre, double deg) {
            cv::Mat img(480, 640, CV_8U, cv::Scalar(200));
            const double a0 = deg * CV_PI / 180;
            cv::circle(img, cv::Point(cvRound(16 * centre.x), cvRound(16 * centre.y)), 16 * 80,
                       cv::Scalar(60), cv::FILLED, cv::LINE_AA, 4);
            const cv::Point2d hole(centre.x - 35 * std::cos(a0), centre.y - 35 * std::sin(a0));
            cv::circle(img, cv::Point(cvRound(16 * hole.x), cvRound(16 * hole.y)), 16 * 14,
                       cv::Scalar(200), cv::FILLED, cv::LINE_AA, 4);
            cv::GaussianBlur(img, img, cv::Size(0, 0), 0.8);
            return img;
        };
        const ShapeModel m = ShapeModel::train("DISC", disc({320.3, 240.6}, 0));
        QVERIFY(m.reportedOrigin().x != 0 || m.reportedOrigin().y != 0);
        QVERIFY2(std::hypot(m.trainedOrigin().x - 320.3, m.trainedOrigin().y - 240.6) < 0.5,
                 qPrintable(QString("%1 %2").arg(m.trainedOrigin().x).arg(m.trainedOrigin().y)));
        const ShapeModel back = ShapeModel::fromJson(m.toJson());
        QCOMPARE(back.reportedOrigin().x, m.reportedOrigin().x);
        QCOMPARE(back.reportedOrigin().y, m.reportedOrigin().y);
        ObjectFinder finder;
        finder.addModel(back);
        for (double deg : {0.0, 37.0, 161.0}) {
            const cv::Point2d centre(300.7 + deg / 10, 250.2);
            const FindResult r = finder.find(disc(centre, deg));
            QCOMPARE(r.instances.size(), std::size_t(1));
            const double off = std::hypot(r.instances[0].u - centre.x, r.instances[0].v - centre.y);
            QVERIFY2(off < 0.5, qPrintable(QString("turned %1: %2 px off").arg(deg).arg(off)));
        }
        json old = json::parse(m.toJson());
        old.erase("reported_origin");
        QCOMPARE(ShapeModel::fromJson(old.dump()).reportedOrigin(), cv::Point2d(0, 0));
    }

    void craftedModel_isRefused_issue12_data() {
        QTest::addColumn<std::function<void(json&)>>("edit");
        QTest::addColumn<QString>("fragment");
        using F = std::function<void(json&)>;
        const auto add2 = [](const char* key, double x, double y) {
            return F([=](json& j) {
                j[key].push_back(x);
                j[key].push_back(y);
            });
        };
        QTest::newRow("interior sample outside the radius")
            << add2("interior", 0, 1.5 * ShapeModel::fromJson(trainedJson()).radius())
            << "lies outside the model radius";
        QTest::newRow("interior sample far outside")
            << add2("interior", 5000, 5000) << "\"interior\"[";
        QTest::newRow("interior sample at FLT_MAX")
            << add2("interior", FLT_MAX, FLT_MAX) << "is not a finite number";
        QTest::newRow("interior sample beyond float (inf as float)")
            << add2("interior", 1e39, 0) << "is not a finite number";
        QTest::newRow("hole sample outside the radius") << add2("holes", -4000, 0) << "\"holes\"[";
        QTest::newRow("radius 1 px")
            << F([](json& j) { j["radius_px"] = 1.0; }) << "\"radius_px\" = 1 is out of range";
        QTest::newRow("radius 0.5 px")
            << F([](json& j) { j["radius_px"] = 0.5; }) << "\"radius_px\" = 0.5 is out of range";
        QTest::newRow("radius negative")
            << F([](json& j) { j["radius_px"] = -5; }) << "\"radius_px\" = -5 is out of range";
        QTest::newRow("radius 1e5")
            << F([](json& j) { j["radius_px"] = 1e5; }) << "\"radius_px\" = 100000 is out of range";
        QTest::newRow("radius 1e30")
            << F([](json& j) { j["radius_px"] = 1e30; }) << "\"radius_px\" = 1e+30 is out of range";
        QTest::newRow("radius as text")
            << F([](json& j) { j["radius_px"] = "100"; }) << "\"radius_px\" is not a number";
        QTest::newRow("40 pyramid levels") << F([](json& j) {
            const json l = j["levels"][0];
            j["levels"] = json::array();
            for (int i = 0; i < 40; ++i) j["levels"].push_back(l);
        }) << "40 pyramid levels, more than the limit of 8";
        QTest::newRow("levels abc")
            << F([](json& j) { j["levels"] = "abc"; }) << "\"levels\" is not an array";
        QTest::newRow("no levels")
            << F([](json& j) { j["levels"] = json::array(); }) << "no pyramid levels";
        QTest::newRow("edge point far out")
            << F([](json& j) { j["levels"][0][0] = 1.5 * j["radius_px"].get<double>(); })
            << "\"levels\"[0] point 0";
        QTest::newRow("edge normal not unit")
            << F([](json& j) { j["levels"][0][2] = 5.0; }) << "not a unit vector";
        QTest::newRow("edge point null") << F([](json& j) { j["levels"][1][1] = nullptr; })
                                         << "\"levels\"[1][1] is not a number";
        QTest::newRow("area over the disc")
            << F([](json& j) { j["area_px"] = 1e9; }) << "\"area_px\" = 1e+09 is out of range";
        QTest::newRow("polarity 0") << F([](json& j) { j["polarity"] = 0; }) << "polarity";
        QTest::newRow("symmetry 65") << F([](json& j) { j["symmetry_order"] = 65; })
                                     << "\"symmetry_order\" = 65 is out of range";
        QTest::newRow("symmetry 2.5") << F([](json& j) { j["symmetry_order"] = 2.5; })
                                      << "\"symmetry_order\" is not an integer";
        QTest::newRow("empty name") << F([](json& j) { j["name"] = ""; }) << "\"name\"";
        QTest::newRow("origin with three numbers") << F([](json& j) {
            j["trained_origin"] = {1, 2, 3};
        }) << "\"trained_origin\" has 3";
        QTest::newRow("reported origin beyond the radius") << F([](json& j) {
            j["reported_origin"] = {0, 2 * j["radius_px"].get<double>()};
        }) << "\"reported_origin\"[1]";
        QTest::newRow("reported origin as text")
            << F([](json& j) { j["reported_origin"] = "centre"; })
            << "\"reported_origin\" is not an array";
        QTest::newRow("empty object")
            << F([](json& j) { j = json::object(); }) << "missing field \"format\"";
        QTest::newRow("an array") << F([](json& j) {
            j = json::array({1, 2});
        }) << "not a JSON object";
    }

    void craftedModel_isRefused_issue12() {
        QFETCH(std::function<void(json&)>, edit);
        QFETCH(QString, fragment);
        json j = json::parse(trainedJson());
        edit(j);
        try {
            ShapeModel::fromJson(j.dump());
            QFAIL("the crafted model was accepted");
        } catch (const std::runtime_error& e) {
            QVERIFY2(QString(e.what()).contains(fragment), e.what());
            QVERIFY2(!QString(e.what()).contains('\n'), e.what());
        }
    }

    void nestingBomb_isRefusedUnparsed_issue12() {
        const std::string bomb = std::string(200000, '[') + std::string(200000, ']');
        try {
            ShapeModel::fromJson(bomb);
            QFAIL("accepted");
        } catch (const std::runtime_error& e) {
            QVERIFY2(QString(e.what()).contains("nests 200000 levels deep"), e.what());
        }
    }

    void footprint_ofTheLargestAllowedRadius_isBounded() {
        // The radius limit bounds the footprint's grid: (8192 / 2 + 2) * 2 + 1 cells a side.
        json j = json::parse(trainedJson());
        j["radius_px"] = 8192;
        const ShapeModel m = ShapeModel::fromJson(j.dump());
        const ModelFootprint f(m);
        QVERIFY(f.covers(0, 0) || !f.covers(0, 0));  // built without faulting
        QVERIFY(!f.covers(1e30, -1e30));
        QVERIFY(!f.deepInside(std::numeric_limits<double>::quiet_NaN(), 0));
        QVERIFY(!f.inHole(std::numeric_limits<double>::infinity(), 0));
    }

    void rename_changesTheReportedName() {
        ShapeModel m = ShapeModel::fromJson(trainedJson());
        m.rename("PLATE_B");
        QCOMPARE(ShapeModel::fromJson(m.toJson()).name(), std::string("PLATE_B"));
        ObjectFinder finder;
        finder.addModel(m);
        const auto found = finder.find(plateImage()).instances;
        QCOMPARE(found.size(), std::size_t(1));
        QCOMPARE(found.front().model, std::string("PLATE_B"));
    }
};

QTEST_GUILESS_MAIN(ShapeModelJsonTest)
#include "ShapeModelJsonTest.moc"

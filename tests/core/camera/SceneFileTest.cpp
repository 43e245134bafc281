#include <QtTest>
#include <fstream>

#include "camera/SceneFile.h"
#include "camera/SceneRenderer.h"

using visguide::SceneFile;
using visguide::SceneFileError;

namespace {

void writeText(const QString& path, const std::string& text) {
    std::ofstream out(path.toStdString(), std::ios::binary);
    out << text;
}

// The error message of loading `path`, or "" when it loads.
QString loadError(const QString& path) {
    try {
        SceneFile::load(path.toStdString());
    } catch (const SceneFileError& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

}  // namespace

class SceneFileTest : public QObject {
    Q_OBJECT

  private slots:
    void load_readsCameraRenderAndParts() {
        QTemporaryDir dir;
        const QString path = dir.filePath("s.json");
        writeText(path, R"({"camera": {"x": 400, "y": 10, "table_z": 5, "height_mm": 700,
            "mm_per_px": 0.2, "yaw": 15, "width": 640, "height": 480},
          "render": {"polarity": "bright-on-dark", "noise": 2, "blur": 0.5, "gain": 1.1,
            "seed": 7, "highlights": [{"u": 10, "v": 20, "sigma_px": 5, "amplitude_grey": 9}]},
          "parts": [{"shape": "COIN", "x": 401, "y": 12, "theta": 30},
                    {"shape": "LIG", "x": 420, "y": -3, "theta": -10, "base_height": 3.5,
                     "upside_down": true}]})");
        const SceneFile f = SceneFile::load(path.toStdString());
        QCOMPARE(f.camera.x, 400.0);
        QCOMPARE(f.camera.table_z, 5.0);
        QCOMPARE(f.camera.width, 640);
        QCOMPARE(f.camera.height, 480);
        QCOMPARE(f.polarity, std::string("bright-on-dark"));
        QCOMPARE(f.render.belt_grey, visguide::RenderSettings::brightOnDark().belt_grey);
        QCOMPARE(f.render.noise_sigma, 2.0);
        QCOMPARE(f.render.seed, std::uint64_t(7));
        QCOMPARE(int(f.render.highlights.size()), 1);
        QCOMPARE(int(f.parts.size()), 2);
        const visguide::Scene scene = f.scene();
        QCOMPARE(scene.table_z, 5.0);
        QCOMPARE(scene.parts[1].shape->name, std::string("LIG"));
        QCOMPARE(scene.parts[1].base_height_mm, 3.5);
        QVERIFY(scene.parts[1].upside_down);
        QCOMPARE(scene.parts[0].pose.theta_deg, 30.0);
        // The camera is CameraModel::downLooking with those parameters: the table point under
        // it projects to the image centre.
        const visguide::CameraModel cam = f.camera.model();
        const Eigen::Vector2d uv = cam.project(Eigen::Vector3d(400, 10, 5));
        QVERIFY(std::abs(uv.x() - 319.5) < 1e-9 && std::abs(uv.y() - 239.5) < 1e-9);
    }

    void save_roundTripsToTheSameImage() {
        QTemporaryDir dir;
        const QString a = dir.filePath("a.json"), b = dir.filePath("b.json");
        writeText(a, R"({"render": {"noise": 1.5, "gradient": 0.2, "gradient_shape": "radial",
            "seed": 3}, "parts": [{"shape": "TE", "x": 450, "y": 5, "theta": 12.5}]})");
        const SceneFile f = SceneFile::load(a.toStdString());
        f.save(b.toStdString());
        const SceneFile g = SceneFile::load(b.toStdString());
        QCOMPARE(g.toJson(), f.toJson());
        const cv::Mat ia = visguide::SceneRenderer(f.camera.model(), f.render).render(f.scene());
        const cv::Mat ib = visguide::SceneRenderer(g.camera.model(), g.render).render(g.scene());
        QCOMPARE(cv::norm(ia, ib, cv::NORM_INF), 0.0);
        QVERIFY(!QFile::exists(b + ".tmp"));
    }

    // A part of another colour: its own grey, kept through a save, rendered as given; the
    // others take the render's part_grey.
    void partGrey_rendersThatPartInItsOwnGrey() {
        QTemporaryDir dir;
        const QString a = dir.filePath("a.json"), b = dir.filePath("b.json");
        writeText(a, R"({"camera": {"width": 320, "height": 240}, "render": {"belt_grey": 128,
            "part_grey": 40}, "parts": [{"shape": "COIN", "x": 425, "y": 0, "grey": 220},
            {"shape": "COIN", "x": 475, "y": 0}]})");
        const SceneFile f = SceneFile::load(a.toStdString());
        QCOMPARE(*f.parts[0].grey, 220.0);
        QVERIFY(!f.parts[1].grey);
        f.save(b.toStdString());
        const SceneFile g = SceneFile::load(b.toStdString());
        QCOMPARE(g.toJson(), f.toJson());
        const visguide::Scene scene = g.scene();
        const visguide::RenderResult rr =
            visguide::SceneRenderer(g.camera.model(), g.renderSettings(scene))
                .renderWithTruth(scene);
        double lit = 0, dark = 0;
        for (const auto& t : rr.parts) {
            const cv::Point c(cvRound(t.uv_C.x()), cvRound(t.uv_C.y()));
            double lo = 0, hi = 0;  // over a window around C (which may lie in a hole)
            cv::minMaxLoc(rr.image(cv::Rect(c - cv::Point(20, 20), cv::Size(41, 41))), &lo, &hi);
            if (t.id == scene.parts[0].id)
                lit = hi;
            else
                dark = lo;
        }
        QVERIFY2(lit > 200 && dark < 60, qPrintable(QString("%1 %2").arg(lit).arg(dark)));
    }

    void cell_isMergedAndOverriddenKeyByKey() {
        QTemporaryDir dir;
        writeText(dir.filePath("cell.json"),
                  R"({"camera": {"x": 300, "mm_per_px": 0.3}, "render": {"noise": 4, "seed": 9}})");
        writeText(dir.filePath("s.json"),
                  R"({"cell": "cell.json", "render": {"seed": 2}, "parts": []})");
        const SceneFile f = SceneFile::load(dir.filePath("s.json").toStdString());
        QCOMPARE(f.camera.x, 300.0);
        QCOMPARE(f.camera.mm_per_px, 0.3);
        QCOMPARE(f.render.noise_sigma, 4.0);
        QCOMPARE(f.render.seed, std::uint64_t(2));
    }

    void load_badInputNamesTheProblem_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("expected");
        QTest::newRow("bad json") << "{\"parts\": ["
                                  << "not valid JSON";
        QTest::newRow("unknown shape") << R"({"parts": [{"shape": "GEAR"}]})"
                                       << "unknown part 'GEAR' (known: ";
        QTest::newRow("no shape") << R"({"parts": [{"x": 1}]})"
                                  << "parts[0] has no \"shape\"";
        QTest::newRow("infinite") << R"({"parts": [{"shape": "LIG", "x": 1e999}]})"
                                  << "not a finite number";
        QTest::newRow("text number") << R"({"camera": {"x": "nan"}})"
                                     << "camera.x must be a number";
        QTest::newRow("unknown key") << R"({"parts": [{"shape": "LIG", "thetta": 3}]})"
                                     << "unknown key \"thetta\" in parts[0]";
        QTest::newRow("bad part grey") << R"({"parts": [{"shape": "LIG", "grey": -3}]})"
                                       << "parts[0].grey must be 0 .. 1000";
        QTest::newRow("bad polarity") << R"({"render": {"polarity": "grey"}})"
                                      << "render.polarity \"grey\"";
        QTest::newRow("bad gradient") << R"({"render": {"gradient": 1.5}})"
                                      << "gradient = 1.5";
        QTest::newRow("bad size") << R"({"camera": {"width": 12.5}})"
                                  << "camera.width = 12.5 must be a whole number";
        QTest::newRow("zero scale") << R"({"camera": {"mm_per_px": 0}})"
                                    << "camera.mm_per_px must be > 0";
        QTest::newRow("missing cell") << R"({"cell": "nowhere.json"})"
                                      << "nowhere.json: no such file";
        // Issue 12: the JSON library recursed on a nesting bomb; a 400 MP camera rendered for
        // minutes.
        QTest::newRow("nesting bomb")
            << "{\"parts\": " + QString(100000, '[') + QString(100000, ']') + "}"
            << "nests 100001 levels deep, more than the limit of 64";
        QTest::newRow("camera over 100 MP") << R"({"camera": {"width": 20000, "height": 20000}})"
                                            << "camera image 20000x20000 is over the limit";
    }

    void load_badInputNamesTheProblem() {
        QFETCH(QString, text);
        QFETCH(QString, expected);
        QTemporaryDir dir;
        const QString path = dir.filePath("bad.json");
        writeText(path, text.toStdString());
        const QString error = loadError(path);
        QVERIFY2(error.contains(expected), qPrintable(error));
        QVERIFY2(error.startsWith(path) || error.contains("nowhere.json"), qPrintable(error));
    }

    void load_missingFileSaysSo() {
        const QString error = loadError("/nonexistent/scene.json");
        QVERIFY2(error.contains("/nonexistent/scene.json: no such file"), qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(SceneFileTest)
#include "SceneFileTest.moc"

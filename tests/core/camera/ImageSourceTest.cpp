#include <QtTest>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "camera/CameraRig.h"
#include "camera/FileImageSource.h"
#include "camera/SimulatedCamera.h"
#include "scene/PartLibrary.h"

using namespace visguide;

class ImageSourceTest : public QObject {
    Q_OBJECT

  private slots:
    void fileSource_missingFile_namesIt() {
        try {
            FileImageSource src("/nonexistent/dir/img.png");
            QFAIL("expected an exception");
        } catch (const std::runtime_error& e) {
            QVERIFY(QString(e.what()).contains("/nonexistent/dir/img.png"));
            QVERIFY(QString(e.what()).contains("does not exist"));
        }
        QVERIFY_EXCEPTION_THROWN(FileImageSource(std::vector<std::string>{}),
                                 std::invalid_argument);
    }

    void fileSource_notAnImage_saysSo() {
        QTemporaryDir dir;
        const std::string path = (dir.path() + "/notes.png").toStdString();
        std::ofstream(path) << "this is not a PNG";
        try {
            FileImageSource src(path);
            QFAIL("expected an exception");
        } catch (const std::runtime_error& e) {
            QVERIFY(QString(e.what()).contains("does not decode"));
        }
        QVERIFY_EXCEPTION_THROWN(FileImageSource(dir.path().toStdString()), std::runtime_error);
    }

    void fileSource_replaysFilesInOrderAsGrey() {
        QTemporaryDir dir;
        std::vector<std::string> paths;
        for (int i = 0; i < 2; ++i) {
            cv::Mat img(30, 40, CV_8UC3, cv::Scalar(10 * (i + 1), 10 * (i + 1), 10 * (i + 1)));
            paths.push_back((dir.path() + QString("/f%1.png").arg(i)).toStdString());
            QVERIFY(cv::imwrite(paths.back(), img));
        }
        FileImageSource src(paths, "replay");
        QCOMPARE(src.size(), cv::Size(40, 30));
        QCOMPARE(QString::fromStdString(src.name()), QString("replay"));
        for (int expected : {10, 20, 10}) {
            const cv::Mat g = src.grab();
            QCOMPARE(g.type(), CV_8UC1);
            QCOMPARE(int(g.at<uchar>(5, 5)), expected);
        }
    }

    void simulatedCamera_rendersTheSharedSceneReproducibly() {
        auto scene = std::make_shared<Scene>();
        scene->addPart(samplePart("COIN"), {450, 0, 0});
        RenderSettings s;
        s.noise_sigma = 2;
        const CameraModel cam = CameraModel::downLooking(450, 0, 0, 800, 0.25);
        SimulatedCamera a("a", cam, scene, s), b("b", cam, scene, s);
        const cv::Mat a0 = a.grab(), a1 = a.grab();
        QCOMPARE(cv::norm(a0, b.grab(), cv::NORM_INF), 0.0);  // same seed sequence
        QVERIFY(cv::norm(a0, a1, cv::NORM_L1) > 0);           // noise changes frame to frame
        QCOMPARE(a.frameCount(), std::uint64_t(2));
        QCOMPARE(int(a.lastFrame().parts.size()), 1);
        // Moving a part in the shared scene changes the next image.
        const double before = cv::sum(a.grabWithTruth().coverage)[0];
        scene->parts.clear();
        QVERIFY(before > 1000);
        QCOMPARE(cv::sum(a.grabWithTruth().coverage)[0], 0.0);
        QVERIFY_EXCEPTION_THROWN(SimulatedCamera("x", cam, nullptr), std::invalid_argument);
    }

    void rig_holdsNamedCameras() {
        auto scene = std::make_shared<Scene>();
        // Two cameras by name, as a cell with a second camera over the belt would hold them (the
        // sample cell's own rig, from its description, is tested in CellFileTest).
        CameraRig rig;
        const CameraModel cam1 = CameraModel::downLooking(450, 0, 0, 800, 0.25);
        const CameraModel cam2 = CameraModel::downLooking(0, 500, 0, 800, 0.25, 90);
        rig.add("cam1", std::make_shared<SimulatedCamera>("cam1", cam1, scene, RenderSettings()),
                cam1);
        rig.add("cam2", std::make_shared<SimulatedCamera>("cam2", cam2, scene, RenderSettings()),
                cam2);
        QCOMPARE(rig.names(), (std::vector<std::string>{"cam1", "cam2"}));
        QCOMPARE(rig.source("cam1").size(), cv::Size(1280, 1024));
        QVERIFY(
            (rig.model("cam1").project(Eigen::Vector3d(450, 0, 0)) - Eigen::Vector2d(639.5, 511.5))
                .norm() < 1e-9);
        try {
            rig.source("cam3");
            QFAIL("expected an exception");
        } catch (const std::out_of_range& e) {
            QVERIFY(QString(e.what()).contains("cam3"));
            QVERIFY(QString(e.what()).contains("cam1, cam2"));
        }
        QVERIFY_EXCEPTION_THROWN(rig.add("cam1", rig.sourcePtr("cam2"), rig.model("cam2")),
                                 std::invalid_argument);
    }
};

QTEST_GUILESS_MAIN(ImageSourceTest)
#include "ImageSourceTest.moc"

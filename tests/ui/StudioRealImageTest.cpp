// VisGuide Studio on real images (issue 10, with issue 13's operator rules), through its real
// widgets: real photographs from Debian's opencv-doc and python3-skimage packages opened in the
// camera view (one through the File menu's own file dialog), a folder stepped through with the
// camera toolbar's buttons, an MJPEG video written here played live, a region of interest dragged
// in the view (saved with the calibration, in the database and as a YAML `visguide locate` reads,
// undone with Ctrl+Z), a polygon clicked and closed with Enter, and a class trained from a box
// dragged around one sweet of a photograph, then located in it.
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "StudioSession.h"
#include "calib/Calibration.h"
#include "calib/RectifiedView.h"
#include "camera/LensUndistorter.h"
#include "store/ModelDatabase.h"
#include "vision/ShapeModel.h"
#include "widgets/CameraSourceBar.h"
#include "widgets/CameraView.h"
#include "widgets/MainWindow.h"

using namespace visguide;
using namespace visguide::ui;

namespace {

const QString kOpencvData = QStringLiteral("/usr/share/doc/opencv-doc/examples/data/");
const QString kSkimageData = QStringLiteral("/usr/lib/python3/dist-packages/skimage/data/");
// One sweet of smarties.png (a green one; its colour-circle fit in
// tests/core/vision/photos/smarties.json: centre (268.59, 117.19), radius 26.35 px).
const QPointF kSweet(268.59, 117.19);

// A camera calibration of unknown image size (as `visguide calibrate --pairs` without
// --image-size writes it): 0.25 mm per pixel, reflected as a down-looking camera sees.
Calibration photoCalibration() {
    Calibration c;
    c.model = CalibrationModel::Similarity;
    c.H_base_px << 0.25, 0, 250, 0, -0.25, 100, 0, 0, 1;
    c.table_z = 110;
    c.rms_mm = 0.01;
    return c;
}

}  // namespace

class StudioRealImageTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::unique_ptr<StudioSession> s_;
    std::unique_ptr<MainWindow> w_;

    CameraSourceBar* bar() const { return w_->cameraSourceBar(); }
    CameraView* view() const { return w_->cameraView(); }
    // The toolbar's button for an action, clicked as the operator clicks it.
    void click(QAction* a) {
        QWidget* b = bar()->buttonFor(a);
        QVERIFY2(b && b->isVisible(), qPrintable(a->objectName()));
        QVERIFY2(b->isEnabled(), qPrintable(a->objectName() + " disabled"));
        QTest::mouseClick(b, Qt::LeftButton);
    }
    // A drag in the camera view from pixel a to pixel b (left button).
    void drag(QPointF a, QPointF b) {
        const QPoint from = view()->pixelToWidget(a).toPoint();
        const QPoint to = view()->pixelToWidget(b).toPoint();
        QTest::mousePress(view(), Qt::LeftButton, Qt::NoModifier, from);
        QTest::mouseMove(view(), (from + to) / 2);
        QTest::mouseMove(view(), to);
        QTest::mouseRelease(view(), Qt::LeftButton, Qt::NoModifier, to);
    }
    static bool photosInstalled() {
        return QFileInfo::exists(kOpencvData + "smarties.png") &&
               QFileInfo::exists(kSkimageData + "coins.png");
    }

  private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        // Qt's own file dialog (no platform one), so that the test can fill it in.
        QApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
        QVERIFY(dir_.isValid());
        if (!photosInstalled())
            QSKIP(
                "opencv-doc and python3-skimage are not installed (resources/bootstrap.sh "
                "installs them)");
        photoCalibration().save(dir_.filePath("photo-cal.yml").toStdString());
        s_ = std::make_unique<StudioSession>(dir_.filePath("models.db"));
        w_ = std::make_unique<MainWindow>(s_.get());
        w_->resize(1280, 800);
        w_->show();
        QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
        QApplication::setActiveWindow(w_.get());
        QVERIFY(QTest::qWaitForWindowActive(w_.get()));
    }

    // Each test as the operator meets the window: active, keyboard focus in it (a dialog that
    // closed leaves no window active on the offscreen platform).
    void init() {
        if (!w_) return;
        w_->activateWindow();
        QApplication::setActiveWindow(w_.get());
        QVERIFY(QTest::qWaitForWindowActive(w_.get()));
    }

    // File > Open image... through its own dialog: the photograph is shown at its size, the
    // toolbar names it, and without a camera calibration it is shown but not located (said so).
    void openImage_throughTheFileDialog_showsThePhotograph() {
        const QString path = kSkimageData + "coins.png";
        QSignalSpy changed(s_.get(), &StudioSession::cameraSourceChanged);
        QTimer::singleShot(0, this, [path] {
            // The dialog is modal: fill it in from the event loop it runs.
            for (int i = 0; i < 100; ++i) {
                auto* d = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
                if (d) {
                    // As the operator does: type the path into the file name box, press Enter.
                    auto* edit = d->findChild<QLineEdit*>("fileNameEdit");
                    if (!edit) return;
                    edit->setText(path);
                    QTest::keyClick(edit, Qt::Key_Return);
                    return;
                }
                QTest::qWait(20);
            }
        });
        bar()->openImageAction()->trigger();
        QCOMPARE(changed.count(), 1);
        QVERIFY(s_->showsRealImage());
        QCOMPARE(view()->image().size(), QSize(384, 303));
        QVERIFY(bar()->sourceLabel()->text().contains("coins.png"));
        QVERIFY(!bar()->simulatedAction()->isChecked());
        QVERIFY(s_->frameProblem().contains("calibration"));
        QVERIFY(view()->overlay().instances.isEmpty());
        // The simulated tool is not in a photograph: no teaching on it, said in one line.
        QVERIFY(s_->teachBlocker().contains("real image"));
        QVERIFY(view()->overlay().fingers.isEmpty());
    }

    // A folder of three photographs (two colour, one grey; three sizes), stepped through with the
    // toolbar's Next and Previous buttons and Alt+Right from the keyboard.
    void openFolder_stepsThroughItsImages_withTheToolbar() {
        QTemporaryDir folder;
        QVERIFY(QFile::copy(kSkimageData + "coins.png", folder.filePath("a-coins.png")));
        QVERIFY(QFile::copy(kOpencvData + "smarties.png", folder.filePath("b-smarties.png")));
        QVERIFY(QFile::copy(kOpencvData + "pic1.png", folder.filePath("c-pic1.png")));
        QVERIFY(s_->openFolder(folder.path()));
        QCOMPARE(s_->frameCount(), 3);
        QCOMPARE(view()->image().size(), QSize(384, 303));
        QVERIFY(bar()->sourceLabel()->text().contains("a-coins.png (1 of 3)"));
        QVERIFY(!bar()->previousAction()->isEnabled());
        click(bar()->nextAction());
        QCOMPARE(view()->image().size(), QSize(413, 356));
        QVERIFY(bar()->sourceLabel()->text().contains("b-smarties.png (2 of 3)"));
        // Colour converted to grey by the one rule: the view shows what the locator sees.
        QCOMPARE(view()->image().format(), QImage::Format_Grayscale8);
        view()->setFocus();
        QTest::keyClick(w_.get(), Qt::Key_Right, Qt::AltModifier);
        QCOMPARE(view()->image().size(), QSize(400, 300));
        QCOMPARE(s_->frameIndex(), 2);
        QVERIFY(!bar()->nextAction()->isEnabled());  // the last image
        click(bar()->previousAction());
        click(bar()->previousAction());
        QCOMPARE(s_->frameIndex(), 0);
        QCOMPARE(view()->image().size(), QSize(384, 303));
        QVERIFY(!bar()->liveAction()->isEnabled());  // a folder is stepped, not streamed
    }

    // An MJPEG video (colour frames: OpenCV cannot read back its own grey MJPEG) played with the
    // toolbar's Live toggle: every frame shown in turn, and live stops by itself at the end.
    void openVideo_liveToggle_playsEveryFrame_andStopsAtTheEnd() {
        const QString path = dir_.filePath("belt.avi");
        {
            cv::VideoWriter writer(path.toStdString(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                                   10, cv::Size(320, 240), true);
            QVERIFY(writer.isOpened());
            for (int i = 0; i < 6; ++i) {
                cv::Mat frame(240, 320, CV_8UC3, cv::Scalar(210, 205, 200));
                cv::circle(frame, {60 + 40 * i, 120}, 25, cv::Scalar(40, 60, 50), cv::FILLED);
                writer.write(frame);
            }
        }
        QVERIFY(s_->openVideo(path));
        QCOMPARE(view()->image().size(), QSize(320, 240));
        QVERIFY(bar()->liveAction()->isEnabled());
        QVERIFY(!bar()->previousAction()->isEnabled());
        QSignalSpy frames(s_.get(), &StudioSession::cameraSourceChanged);
        QSignalSpy live(s_.get(), &StudioSession::liveChanged);
        click(bar()->liveAction());
        QVERIFY(s_->isLive());
        QVERIFY(bar()->liveAction()->isChecked());
        QTRY_VERIFY_WITH_TIMEOUT(!s_->isLive(), 10000);
        QCOMPARE(s_->frameIndex(), 5);
        QVERIFY(!bar()->liveAction()->isChecked());
        QCOMPARE(live.count(), 2);  // on, then off at the end
        QVERIFY(frames.count() >= 5);
        // The last frame is shown: its disc at u = 260 is dark, where the first frame's belt was.
        const QImage shown = view()->image();
        QVERIFY(qGray(shown.pixel(260, 120)) < 100);
        QVERIFY(qGray(shown.pixel(60, 120)) > 150);
    }

    // Train from a box: the operator names the class in the toolbar, presses "Train from box",
    // drags a box around one sweet of smarties.png; the class is stored, and the sweets of the
    // photograph (six colours, touching, shadows) are located in it, the trained one where the
    // colour-circle fit puts it. Undo removes the class again.
    void trainFromBox_onAPhotograph_classLocatedInIt() {
        QVERIFY(s_->loadCameraCalibration(dir_.filePath("photo-cal.yml")));
        QVERIFY(s_->openImage(kOpencvData + "smarties.png"));
        QVERIFY2(s_->frameProblem().isEmpty(), qPrintable(s_->frameProblem()));
        QLineEdit* name = bar()->trainNameEdit();
        QTest::mouseClick(name, Qt::LeftButton);
        QVERIFY(name->hasFocus());
        name->selectAll();
        QTest::keyClicks(name, "SWEET");
        QTest::keyClick(name, Qt::Key_Return);
        click(bar()->trainBoxAction());
        QCOMPARE(view()->drawTool(), CameraView::DrawTool::Rectangle);
        QVERIFY(view()->hasFocus());  // Escape would cancel it
        QSignalSpy library(s_.get(), &StudioSession::libraryChanged);
        drag({236, 84}, {302, 152});
        QCOMPARE(view()->drawTool(), CameraView::DrawTool::None);
        QCOMPARE(library.count(), 1);
        QVERIFY(s_->hasClass("SWEET"));
        const auto instances = view()->overlay().instances;
        int nearTrained = 0;
        for (const auto& i : instances) {
            QVERIFY(i.label.startsWith("SWEET"));
            if (std::hypot(i.uv_obj.x() - kSweet.x(), i.uv_obj.y() - kSweet.y()) < 3) ++nearTrained;
        }
        qInfo("trained from the box: %d sweets located in smarties.png", int(instances.size()));
        {
            QElapsedTimer t;
            t.start();
            const int n = 5;
            for (int i = 0; i < n; ++i) s_->locateAll();
            qInfo("a frame of smarties.png (413x356) planned and drawn: %.1f ms (mean of %d)",
                  double(t.elapsed()) / n, n);
        }
        QCOMPARE(nearTrained, 1);
        // Against the colour-circle truth of tests/core/vision/photos/smarties.json (RealPhotoTest
        // finds 8 of the 10 whole sweets, none false, with a model taught at a point).
        QFile truthFile(QStringLiteral(VISGUIDE_SAMPLES_DIR) +
                        "/../tests/core/vision/photos/smarties.json");
        QVERIFY(truthFile.open(QIODevice::ReadOnly));
        const QJsonArray parts = QJsonDocument::fromJson(truthFile.readAll())["parts"].toArray();
        int whole = 0, wholeFound = 0, cutFound = 0, falseReports = 0;
        for (const auto& p : parts) {
            const QJsonObject o = p.toObject();
            const bool cut = o["cut_by_border"].toBool();
            whole += cut ? 0 : 1;
            for (const auto& i : instances)
                if (std::hypot(i.uv_obj.x() - o["u"].toDouble(), i.uv_obj.y() - o["v"].toDouble()) <
                    6) {
                    (cut ? cutFound : wholeFound) += 1;
                    break;
                }
        }
        for (const auto& i : instances) {
            bool near = false;
            for (const auto& p : parts)
                near |= std::hypot(i.uv_obj.x() - p.toObject()["u"].toDouble(),
                                   i.uv_obj.y() - p.toObject()["v"].toDouble()) < 6;
            falseReports += near ? 0 : 1;
        }
        qInfo("smarties.png: %d of %d whole sweets located, %d cut by the border, %d false",
              wholeFound, whole, cutFound, falseReports);
        QCOMPARE(falseReports, 0);
        // Measured: 7 of 10 whole (the model taught at a point finds 8), 2 cut by the border.
        QVERIFY2(wholeFound >= 7, qPrintable(QString::number(wholeFound)));
        QVERIFY(s_->lastRun().first().why.contains("no taught grip"));

        QTest::keyClick(w_.get(), Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(!s_->hasClass("SWEET"));
        QVERIFY(view()->overlay().instances.isEmpty());
        QAction* redo = w_->findChild<QAction*>("redoAction");
        QVERIFY(redo && !redo->shortcut().isEmpty());
        QTest::keySequence(w_.get(), redo->shortcut());  // the platform's redo key
        QVERIFY(s_->hasClass("SWEET"));
        QVERIFY(view()->overlay().instances.size() >= 8);
    }

    // Issue 13's other way: a plain click on the part with "Train from box" pressed trains the part
    // under the click (`visguide train --at`). Here it trains SWEET again, from the same sweet: a
    // new model for an existing class, located as before; undo gives back the box's model.
    void trainByClick_onASweet_retrainsTheClass_undoGivesTheOldModelBack() {
        const std::string boxModel = s_->database().loadClass("SWEET")->model_json;
        QCOMPARE(bar()->trainNameEdit()->text(), QString("SWEET"));
        QSignalSpy messages(s_.get(), &StudioSession::message);
        const int steps = s_->undoStack()->index();
        click(bar()->trainBoxAction());
        QTest::mouseClick(view(), Qt::LeftButton, Qt::NoModifier,
                          view()->pixelToWidget(kSweet).toPoint());
        QVERIFY(!messages.isEmpty());
        bool said = false;
        for (const auto& m : messages) said |= m.first().toString().contains("from the part at");
        QVERIFY(said);
        QCOMPARE(s_->undoStack()->index(), steps + 1);
        QCOMPARE(s_->undoStack()->undoText(), QString("Train class SWEET"));
        int found = 0;
        for (const auto& i : view()->overlay().instances)
            if (std::hypot(i.uv_obj.x() - kSweet.x(), i.uv_obj.y() - kSweet.y()) < 3) ++found;
        QCOMPARE(found, 1);
        QVERIFY(view()->overlay().instances.size() >= 8);
        QTest::keyClick(w_.get(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(s_->undoStack()->index(), steps);
        QCOMPARE(s_->database().loadClass("SWEET")->model_json, boxModel);
    }

    // The region of interest dragged in the view: drawn (the outside dimmed), only the inside
    // located, saved with the camera's calibration in the database and in a YAML written for
    // `visguide locate --calib`, reloaded by a new session, and undone with Ctrl+Z.
    void roi_draggedInTheView_locatesInside_savedAndReloaded() {
        QVERIFY(s_->hasClass("SWEET"));
        const int all = view()->overlay().instances.size();
        click(bar()->roiRectangleAction());
        QCOMPARE(view()->drawTool(), CameraView::DrawTool::Rectangle);
        drag({-0.45, -0.45}, {240.45, 355.45});  // the left part of the photograph
        const RegionOfInterest expected = RegionOfInterest::rectangle(0, 0, 241, 356);
        QCOMPARE(s_->regionOfInterest(), expected);
        QCOMPARE(view()->overlay().roi.size(), 4);
        const auto inside = view()->overlay().instances;
        QVERIFY(!inside.isEmpty());
        QVERIFY(inside.size() < all);
        for (const auto& i : inside) QVERIFY2(i.uv_obj.x() < 241, qPrintable(i.label));
        // The dimming: a pixel outside the region is painted darker than the picture.
        const QImage painted = view()->grab().toImage();
        const QPoint out = view()->pixelToWidget({380, 300}).toPoint();
        QVERIFY(qGray(painted.pixel(out)) < qGray(view()->image().pixel(380, 300)));
        // The README's picture of a real photograph in the Studio.
        const QString shots = QStringLiteral(VISGUIDE_BINARY_DIR) + "/screenshots";
        QDir().mkpath(shots);
        QVERIFY(w_->grab().save(shots + "/studio-real-image.png"));

        // A box holding no whole part is refused in one line; nothing stored.
        QSignalSpy refused(s_.get(), &StudioSession::refused);
        click(bar()->trainBoxAction());
        drag({5, 5}, {20, 20});
        QCOMPARE(refused.count(), 1);
        QVERIFY(refused.first().first().toString().contains("Cannot train"));
        QVERIFY(!refused.first().first().toString().contains('\n'));
        QVERIFY(s_->hasClass("SWEET"));  // the class trained before is untouched

        // Saved: in the database, with the calibration...
        {
            const ModelDatabase db =
                ModelDatabase::open(dir_.filePath("models.db").toStdString(), OpenMode::ReadOnly);
            const auto yaml = db.calibrationYaml("camera");
            QVERIFY(yaml);
            QCOMPARE(Calibration::fromYaml(*yaml).roi, expected);
        }
        // ... and as the YAML the command line reads.
        QString error;
        QVERIFY2(s_->saveViewCalibration(dir_.filePath("with-roi.yml"), &error), qPrintable(error));
        QCOMPARE(Calibration::load(dir_.filePath("with-roi.yml").toStdString()).roi, expected);
        // Reloaded by a session opened on the database.
        {
            StudioSession again(dir_.filePath("models.db"));
            QVERIFY(again.cameraCalibration());
            QCOMPARE(again.cameraCalibration()->roi, expected);
            QVERIFY(again.calibration().roi.isWholeImage());  // the simulated cell's is its own
        }
        QTest::keyClick(w_.get(), Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(s_->regionOfInterest().isWholeImage());
        QVERIFY(view()->overlay().roi.isEmpty());
        QCOMPARE(view()->overlay().instances.size(), all);
    }

    // A polygon: clicked corner by corner with the view focused, Backspace takes one back, Enter
    // closes it; Escape cancels a drawing and changes nothing; a region outside the image is
    // refused.
    void roiPolygon_clickedAndClosedWithEnter() {
        click(bar()->roiPolygonAction());
        QCOMPARE(view()->drawTool(), CameraView::DrawTool::Polygon);
        // The fifth click is a slip, taken back with Backspace.
        const QList<QPointF> corners = {{20, 20}, {390, 30}, {380, 330}, {30, 320}, {200, 200}};
        for (const QPointF& c : corners)
            QTest::mouseClick(view(), Qt::LeftButton, Qt::NoModifier,
                              view()->pixelToWidget(c).toPoint());
        QCOMPARE(view()->pendingPolygon().size(), 5);
        QTest::keyClick(view(), Qt::Key_Backspace);
        QCOMPARE(view()->pendingPolygon().size(), 4);
        QTest::keyClick(view(), Qt::Key_Return);
        QCOMPARE(view()->drawTool(), CameraView::DrawTool::None);
        const RegionOfInterest roi = s_->regionOfInterest();
        QCOMPARE(int(roi.polygon().size()), 4);
        for (size_t i = 0; i < 4; ++i) {
            QVERIFY(std::abs(roi.polygon()[i].x - corners[int(i)].x()) < 1.0);
            QVERIFY(std::abs(roi.polygon()[i].y - corners[int(i)].y()) < 1.0);
        }
        click(bar()->roiRectangleAction());
        QTest::keyClick(view(), Qt::Key_Escape);
        QCOMPARE(view()->drawTool(), CameraView::DrawTool::None);
        QCOMPARE(s_->regionOfInterest(), roi);
        QSignalSpy refused(s_.get(), &StudioSession::refused);
        QVERIFY(!s_->setRegionOfInterest(RegionOfInterest::rectangle(100, 100, 400, 50)));
        QCOMPARE(refused.count(), 1);
        QVERIFY(refused.first().first().toString().contains("outside"));
        click(bar()->clearRoiAction());
        QVERIFY(s_->regionOfInterest().isWholeImage());
    }

    // A camera calibration with a lens: the photograph shown (and located, and trained from) is
    // the undistorted one, as `visguide locate` sees it; one made for another image size says so
    // in the toolbar and locates nothing.
    void lens_undistortsTheImageShown_andAnotherSizeIsSaid() {
        LensModel lens;
        lens.camera_matrix = cv::Matx33d(350, 0, 191.5, 0, 350, 151, 0, 0, 1);
        lens.distortion = {-0.35, 0.12, 0, 0, 0};
        lens.image_width = 384;
        lens.image_height = 303;
        Calibration c = photoCalibration();
        c.lens = lens;
        c.image_width = 384;
        c.image_height = 303;
        c.save(dir_.filePath("lens-cal.yml").toStdString());
        QVERIFY(s_->loadCameraCalibration(dir_.filePath("lens-cal.yml")));
        const QString coins = kSkimageData + "coins.png";
        QVERIFY(s_->openImage(coins));
        QVERIFY2(s_->frameProblem().isEmpty(), qPrintable(s_->frameProblem()));
        const cv::Mat raw = cv::imread(coins.toStdString(), cv::IMREAD_GRAYSCALE);
        const cv::Mat expected = LensUndistorter(lens).apply(raw);
        const QImage shown = view()->image();
        QCOMPARE(shown.size(), QSize(384, 303));
        double worst = 0, moved = 0;
        for (int v = 0; v < raw.rows; ++v)
            for (int u = 0; u < raw.cols; ++u) {
                const int g = qGray(shown.pixel(u, v));
                worst = std::max(worst, std::abs(g - double(expected.at<uchar>(v, u))));
                moved = std::max(moved, std::abs(g - double(raw.at<uchar>(v, u))));
            }
        QCOMPARE(worst, 0.0);
        QVERIFY(moved > 50);  // the lens did move pixels: the raw photograph is not shown

        Calibration big = photoCalibration();
        big.image_width = 1280;
        big.image_height = 1024;
        big.save(dir_.filePath("big-cal.yml").toStdString());
        QVERIFY(s_->loadCameraCalibration(dir_.filePath("big-cal.yml")));
        QVERIFY(
            s_->frameProblem().contains("image is 384x303 but the calibration is for 1280x1024"));
        QVERIFY(bar()->sourceLabel()->toolTip().contains("1280x1024"));
        QVERIFY(view()->overlay().instances.isEmpty());
        QCOMPARE(view()->image().size(), QSize(384, 303));  // shown as it is
    }

    // A camera calibration that rectifies (`calibrate --rectify`) for a camera tilted so the top
    // of its view is 8% narrower each side: the image shown is the rectified view, its pixels are
    // read through the view's calibration, and a class trained by a click on a sweet there is
    // located where the sweet lies on the table.
    void rectify_showsTheRectifiedView_andReadsItsPixelsOnTheTablePlane() {
        const cv::Mat photo =
            cv::imread((kOpencvData + "smarties.png").toStdString(), cv::IMREAD_GRAYSCALE);
        const float w = float(photo.cols), h = float(photo.rows), d = 0.08f * w;
        const cv::Point2f from[4] = {{0, 0}, {w, 0}, {w, h}, {0, h}};
        const cv::Point2f to[4] = {{d, 0}, {w - d, 0}, {w, h}, {0, h}};
        const cv::Mat H = cv::getPerspectiveTransform(from, to);  // photograph -> tilted camera
        cv::Mat tilted;
        cv::warpPerspective(photo, tilted, H, photo.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
        const QString tilted_png = dir_.filePath("smarties-tilted.png");
        QVERIFY(cv::imwrite(tilted_png.toStdString(), tilted));
        Calibration c = photoCalibration();
        const cv::Mat Hi = H.inv();
        Eigen::Matrix3d H_photo_tilted;
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k) H_photo_tilted(r, k) = Hi.at<double>(r, k);
        c.model = CalibrationModel::Homography;
        c.H_base_px = photoCalibration().H_base_px * H_photo_tilted;
        c.H_base_px /= c.H_base_px(2, 2);
        c.image_width = photo.cols;
        c.image_height = photo.rows;
        c.rectify = true;
        c.save(dir_.filePath("tilted-cal.yml").toStdString());
        QVERIFY(s_->loadCameraCalibration(dir_.filePath("tilted-cal.yml")));
        QVERIFY(s_->openImage(tilted_png));
        QVERIFY2(s_->frameProblem().isEmpty(), qPrintable(s_->frameProblem()));

        const RectifiedView rv = rectifiedView(c);
        QCOMPARE(view()->image().size(),
                 QSize(rv.calibration.image_width, rv.calibration.image_height));
        QVERIFY(view()->image().size() != QSize(photo.cols, photo.rows));
        const cv::Mat q = H * (cv::Mat_<double>(3, 1) << kSweet.x(), kSweet.y(), 1);
        const Eigen::Vector2d sweet_view =
            rv.toView({q.at<double>(0) / q.at<double>(2), q.at<double>(1) / q.at<double>(2)});
        const Eigen::Vector2d sweet_base = photoCalibration().pixelToBase({kSweet.x(), kSweet.y()});
        const std::optional<QPointF> read = s_->pixelToBase({sweet_view.x(), sweet_view.y()});
        QVERIFY(read);
        QVERIFY(std::hypot(read->x() - sweet_base.x(), read->y() - sweet_base.y()) < 1e-6);

        QVERIFY(s_->trainClassAt("TILTED", {sweet_view.x(), sweet_view.y()}));
        double nearest_mm = INFINITY;
        for (const RunInstance& i : s_->lastRun()) {
            if (i.model != "TILTED") continue;
            const Eigen::Vector3d t = i.X_base_obj.translation();
            nearest_mm =
                std::min(nearest_mm, std::hypot(t.x() - sweet_base.x(), t.y() - sweet_base.y()));
        }
        qInfo("the trained sweet located %.3f mm from its circle fit", nearest_mm);
        QVERIFY(nearest_mm < 1.0);  // the soft shadow's bias: up to 2 px = 0.5 mm (RealPhotoTest)
        QTest::keyClick(w_.get(), Qt::Key_Z, Qt::ControlModifier);  // the class trained, undone
        QVERIFY(!s_->hasClass("TILTED"));

        // A region drawn on the view is stored in the camera image's pixels and drawn back
        // where it was drawn; one reaching beyond what the camera saw is refused; undo clears it.
        const RegionOfInterest drawn = RegionOfInterest::rectangle(40, 40, 300, 250);
        QVERIFY(s_->setRegionOfInterest(drawn));
        const RegionOfInterest stored = s_->cameraCalibration()->roi;
        QCOMPARE(stored.polygon().size(), size_t(4));
        for (size_t k = 0; k < 4; ++k) {
            const Eigen::Vector2d source(stored.polygon()[k].x, stored.polygon()[k].y);
            const Eigen::Vector2d back = rv.toView(source);
            QVERIFY((back - Eigen::Vector2d(drawn.polygon()[k].x, drawn.polygon()[k].y)).norm() <
                    1e-6);
            QVERIFY(std::abs(s_->regionOfInterest().polygon()[k].x - drawn.polygon()[k].x) < 1e-6);
        }
        QVERIFY(
            (rv.toView({stored.polygon()[0].x, stored.polygon()[0].y}) - Eigen::Vector2d(40, 40))
                .norm() < 1e-6);
        QVERIFY(std::abs(stored.polygon()[0].x - 40) > 0.5);  // not stored as drawn
        QSignalSpy refused(s_.get(), &StudioSession::refused);
        QVERIFY(!s_->setRegionOfInterest(RegionOfInterest::rectangle(
            0, 0, rv.calibration.image_width, rv.calibration.image_height)));
        QCOMPARE(refused.count(), 1);
        QTest::keyClick(w_.get(), Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(s_->regionOfInterest().isWholeImage());
        QVERIFY(s_->cameraCalibration()->roi.isWholeImage());
    }

    // "Simulated cell" returns to the simulated camera, its own calibration and teaching.
    void simulatedCell_returnsToTheSimulatedCamera() {
        click(bar()->simulatedAction());
        QVERIFY(!s_->showsRealImage());
        QCOMPARE(view()->image().size(), QSize(1280, 1024));
        QVERIFY(bar()->sourceLabel()->text().contains("simulated"));
        QVERIFY(!bar()->trainBoxAction()->isEnabled());
        QCOMPARE(view()->overlay().fingers.size(), 2);  // the tool's fingerprints again
        QVERIFY(!s_->teachBlocker().contains("real image"));
    }

    // Bad input: a missing file, a file that is not an image, a camera that does not exist: one
    // line each, and the view keeps what it showed (here the simulated cell: last, so that the
    // README screenshot shows no refusal).
    void open_badInput_isRefusedInOneLine_andTheViewStays() {
        const QImage before = view()->image();
        const QString label = bar()->sourceLabel()->text();
        QSignalSpy refused(s_.get(), &StudioSession::refused);
        QVERIFY(!s_->openImage(dir_.filePath("no-such.png")));
        QFile text(dir_.filePath("not-an-image.png"));
        QVERIFY(text.open(QIODevice::WriteOnly));
        text.write("hello");
        text.close();
        QVERIFY(!s_->openImage(text.fileName()));
        QVERIFY(!s_->openVideo(text.fileName()));
        QVERIFY(!s_->openCamera(97));
        QVERIFY(!s_->openFolder(dir_.filePath("no-such-folder")));
        QCOMPARE(refused.count(), 5);
        for (const auto& r : refused) QVERIFY(!r.first().toString().contains('\n'));
        QVERIFY(refused.at(0).first().toString().contains("does not exist"));
        QVERIFY(refused.at(1).first().toString().contains("does not decode"));
        QVERIFY(refused.at(3).first().toString().contains("camera 97"));
        QCOMPARE(view()->image(), before);
        QCOMPARE(bar()->sourceLabel()->text(), label);
    }
};

QTEST_MAIN(StudioRealImageTest)
#include "StudioRealImageTest.moc"

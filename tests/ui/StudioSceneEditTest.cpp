// Scene editing on the simulated table from the camera view (issue 13), through the real window:
// a part dragged with the mouse moves with the cursor on the table plane, [ ] and Shift+wheel turn
// it about its centre of mass, each one undo step (Ctrl+Z, Ctrl+Shift+Z); a part laid or dragged
// onto another rests on top of it (no interpenetration) and comes down when the one under it goes;
// a press on the empty belt (a pan of the view) moves nothing.
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QWheelEvent>
#include <QtTest>
#include <cmath>

#include "PartStacking.h"
#include "SceneEditor.h"
#include "StudioSession.h"
#include "cell/PolygonGeometry.h"
#include "scene/PartLibrary.h"
#include "widgets/CameraView.h"
#include "widgets/MainWindow.h"
#include "widgets/TeachFlowWidget.h"

using namespace visguide;
using namespace visguide::ui;

namespace {
ScenePart partNamed(const Scene& scene, const std::string& name) {
    for (const ScenePart& p : scene.parts)
        if (p.shape->name == name) return p;
    return {};
}
Eigen::Vector2d centreOf(const ScenePart& p) { return p.pointInBase(p.shape->centroid()); }
// A point of the part's material (inside its outline, off its holes) nearest its centre of mass:
// an L-shaped part's centre of mass lies off the part.
Eigen::Vector2d onPart(const ScenePart& p) {
    const Polygon2d outline = p.outlineInBase();
    const std::vector<Polygon2d> holes = p.holesInBase();
    const Eigen::Vector2d c = centreOf(p);
    Eigen::Vector2d best = c;
    double best_d = INFINITY;
    for (double dx = -40; dx <= 40; dx += 0.5)
        for (double dy = -40; dy <= 40; dy += 0.5) {
            const Eigen::Vector2d q = c + Eigen::Vector2d(dx, dy);
            if (!polygon::contains(outline, q)) continue;
            bool in_hole = false;
            for (const Polygon2d& h : holes) in_hole = in_hole || polygon::contains(h, q);
            // 2 mm inside the outline, so that a pixel's rounding stays on the part.
            double edge = INFINITY;
            for (size_t i = 0; i < outline.size(); ++i)
                edge = std::min(edge, polygon::pointSegmentDistance(
                                          q, outline[i], outline[(i + 1) % outline.size()]));
            if (in_hole || edge < 2) continue;
            if ((q - c).norm() < best_d) {
                best_d = (q - c).norm();
                best = q;
            }
        }
    return best;
}
}  // namespace

class StudioSceneEditTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::unique_ptr<StudioSession> s_;
    std::unique_ptr<MainWindow> w_;

    CameraView* view() const { return w_->cameraView(); }
    QPoint widgetAt(const Eigen::Vector2d& xy) const {
        return view()->pixelToWidget(s_->baseToPixel({xy.x(), xy.y()})).toPoint();
    }
    // A drag with the left button, in a few steps, as a hand does.
    void drag(QPoint from, QPoint to) {
        QTest::mousePress(view(), Qt::LeftButton, Qt::NoModifier, from);
        for (int i = 1; i <= 4; ++i) QTest::mouseMove(view(), from + (to - from) * i / 4);
        QTest::mouseRelease(view(), Qt::LeftButton, Qt::NoModifier, to);
    }
    void key(Qt::Key k, Qt::KeyboardModifiers m = Qt::NoModifier) {
        QApplication::setActiveWindow(w_.get());
        QTest::keyClick(QApplication::focusWidget() ? QApplication::focusWidget() : w_.get(), k, m);
    }
    // Edit > Redo by its shortcut (the platform's: Ctrl+Shift+Z or Ctrl+Y).
    void redo() {
        QApplication::setActiveWindow(w_.get());
        QTest::keySequence(w_.get(), w_->findChild<QAction*>("redoAction")->shortcut());
    }
    void shiftWheel(QPoint at, int notches) {
        QWheelEvent e(QPointF(at), QPointF(view()->mapToGlobal(at)), QPoint(),
                      QPoint(0, 120 * notches), Qt::NoButton, Qt::ShiftModifier, Qt::NoScrollPhase,
                      false);
        QApplication::sendEvent(view(), &e);
    }
    // The base-frame displacement a widget drag stands for.
    QPointF baseDelta(QPoint from, QPoint to) const {
        return *s_->pixelToBase(view()->widgetToPixel(to)) -
               *s_->pixelToBase(view()->widgetToPixel(from));
    }

  private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(dir_.isValid());
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir_.filePath("config"));
        s_ = std::make_unique<StudioSession>(dir_.filePath("models.db"));
        w_ = std::make_unique<MainWindow>(s_.get());
        w_->resize(1280, 800);
        w_->show();
        QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
        QApplication::setActiveWindow(w_.get());
        QVERIFY(QTest::qWaitForWindowActive(w_.get()));
    }
    void init() { s_->loadSampleCell(); }

    void drag_movesThePartWithTheCursor_oneUndoStep() {
        const ScenePart te = partNamed(s_->scene(), "TE");
        QVERIFY(te.id);
        const int steps = s_->undoStack()->count();
        const QPoint from = widgetAt(onPart(te));
        const QPoint to = from + QPoint(-30, 25);
        QCOMPARE(s_->partAt(view()->widgetToPixel(from)), te.id);
        drag(from, to);
        const ScenePart moved = *s_->scene().find(te.id);
        const QPointF d = baseDelta(from, to);
        QVERIFY2(std::abs(moved.pose.x - te.pose.x - d.x()) < 0.01 &&
                     std::abs(moved.pose.y - te.pose.y - d.y()) < 0.01,
                 qPrintable(QStringLiteral("moved by %1, %2; the cursor by %3, %4")
                                .arg(moved.pose.x - te.pose.x)
                                .arg(moved.pose.y - te.pose.y)
                                .arg(d.x())
                                .arg(d.y())));
        QCOMPARE(moved.pose.theta_deg, te.pose.theta_deg);
        QCOMPARE(s_->undoStack()->count(), steps + 1);  // the whole drag: one step
        QCOMPARE(w_->sceneEditor()->selected(), te.id);
        // The picture follows: the part's centre is foreground where it now lies.
        QCOMPARE(s_->partAt(view()->widgetToPixel(to)), te.id);

        key(Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(s_->scene().find(te.id)->pose.x, te.pose.x);
        QCOMPARE(s_->scene().find(te.id)->pose.y, te.pose.y);
        redo();
        QCOMPARE(s_->scene().find(te.id)->pose.x, moved.pose.x);
    }

    void pressOnTheBelt_movesNoPart_andIsNoUndoStep() {
        const std::vector<ScenePart> before = s_->scene().parts;
        const int steps = s_->undoStack()->count();
        // A corner of the image, far from every part.
        const QPoint from = view()->pixelToWidget({20, 20}).toPoint();
        QCOMPARE(s_->partAt({20, 20}), 0);
        drag(from, from + QPoint(40, 30));
        QCOMPARE(s_->undoStack()->count(), steps);
        for (size_t i = 0; i < before.size(); ++i) {
            QCOMPARE(s_->scene().parts[i].pose.x, before[i].pose.x);
            QCOMPARE(s_->scene().parts[i].pose.y, before[i].pose.y);
        }
        view()->fitToWindow();
    }

    // ] three times: 15 deg about the centre of mass, one undo step; Shift+wheel turns the part
    // under the cursor.
    void keysAndShiftWheel_turnThePart_aboutItsCentre_undoable() {
        const ScenePart te = partNamed(s_->scene(), "TE");
        const QPoint at = widgetAt(onPart(te));
        QTest::mouseClick(view(), Qt::LeftButton, Qt::NoModifier, at);  // selects, moves nothing
        QCOMPARE(w_->sceneEditor()->selected(), te.id);
        QCOMPARE(s_->scene().find(te.id)->pose.x, te.pose.x);
        view()->setFocus();
        const int steps = s_->undoStack()->count();
        for (int i = 0; i < 3; ++i) key(Qt::Key_BracketRight);
        const ScenePart turned = *s_->scene().find(te.id);
        QVERIFY2(
            std::abs(std::remainder(turned.pose.theta_deg - te.pose.theta_deg - 15, 360)) < 1e-9,
            qPrintable(QString::number(turned.pose.theta_deg)));
        QVERIFY((centreOf(turned) - centreOf(te)).norm() < 1e-9);
        QCOMPARE(s_->undoStack()->count(), steps + 1);  // the presses in a row: one step
        key(Qt::Key_BracketLeft);
        QVERIFY(std::abs(std::remainder(
                    s_->scene().find(te.id)->pose.theta_deg - te.pose.theta_deg - 10, 360)) < 1e-9);
        key(Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(std::abs(s_->scene().find(te.id)->pose.theta_deg - te.pose.theta_deg) < 1e-9);

        const ScenePart coin = partNamed(s_->scene(), "COIN");
        shiftWheel(widgetAt(onPart(coin)), 2);
        QCOMPARE(w_->sceneEditor()->selected(), coin.id);
        QVERIFY(std::abs(std::remainder(
                    s_->scene().find(coin.id)->pose.theta_deg - coin.pose.theta_deg - 10, 360)) <
                1e-9);
        // A plain wheel still zooms, and turns nothing.
        const double zoom = view()->zoom();
        QWheelEvent plain(QPointF(at), QPointF(view()->mapToGlobal(at)), QPoint(), QPoint(0, 120),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(view(), &plain);
        QVERIFY(view()->zoom() > zoom);
        QCOMPARE(s_->scene().find(te.id)->pose.theta_deg, te.pose.theta_deg);
        view()->fitToWindow();
    }

    // The COIN dragged onto the LIG strip rests on it; the strip dragged away from under it, the
    // COIN comes down to the table. Ctrl-click places a part on another on top too.
    void partOnAnother_restsOnTop_andComesDownWhenItGoes() {
        const ScenePart lig = partNamed(s_->scene(), "LIG");
        const ScenePart coin = partNamed(s_->scene(), "COIN");
        QCOMPARE(coin.base_height_mm, 0.0);
        drag(widgetAt(onPart(coin)), widgetAt(onPart(lig)));
        const ScenePart up = *s_->scene().find(coin.id);
        QVERIFY(PartStacking::overlap(up, *s_->scene().find(lig.id)));
        QCOMPARE(up.base_height_mm, lig.shape->thickness_mm);
        QCOMPARE(s_->scene().find(lig.id)->base_height_mm, 0.0);
        // Grabbing there takes the COIN, the part on top.
        QCOMPARE(s_->partAt(view()->widgetToPixel(widgetAt(onPart(lig)))), coin.id);

        // Undo puts it back on the table, beside the strip.
        key(Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(s_->scene().find(coin.id)->base_height_mm, 0.0);
        redo();
        QCOMPARE(s_->scene().find(coin.id)->base_height_mm, lig.shape->thickness_mm);

        // The strip pulled out from under it by its free end (the outline's point farthest from
        // the COIN, 1 mm inside): the COIN drops to the table.
        const ScenePart strip = *s_->scene().find(lig.id);
        const Polygon2d outline = strip.outlineInBase();
        Eigen::Vector2d end = outline.front();
        for (const auto& v : outline)
            if ((v - centreOf(up)).norm() > (end - centreOf(up)).norm()) end = v;
        end += (centreOf(strip) - end).normalized() * 1.0;
        QCOMPARE(s_->partAt(s_->baseToPixel({end.x(), end.y()})), lig.id);
        drag(widgetAt(end), widgetAt(end + (end - centreOf(up)).normalized() * 80));
        QVERIFY(!PartStacking::overlap(*s_->scene().find(coin.id), *s_->scene().find(lig.id)));
        QCOMPARE(s_->scene().find(coin.id)->base_height_mm, 0.0);

        // Ctrl-click: a new TE laid on the TE already there rests on it, one undo step.
        const ScenePart te = partNamed(s_->scene(), "TE");
        w_->teachFlow()->shapeBox()->setCurrentText("TE");
        const int steps = s_->undoStack()->count();
        const size_t count = s_->scene().parts.size();
        QTest::mouseClick(view(), Qt::LeftButton, Qt::ControlModifier, widgetAt(onPart(te)));
        QCOMPARE(s_->scene().parts.size(), count + 1);
        QCOMPARE(s_->scene().parts.back().base_height_mm, te.shape->thickness_mm);
        QCOMPARE(s_->undoStack()->count(), steps + 1);
        key(Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(s_->scene().parts.size(), count);
    }

    // Touching outlines are not overlapping ones: side by side stays on the table.
    void stacking_touchingPartsStaySideBySide_overlappingOnesStack() {
        Scene scene;
        const auto strip = samplePart("LIG");  // a straight strip: its outline is convex
        double lo = INFINITY, hi = -INFINITY;
        for (const auto& v : strip->outline) {
            lo = std::min(lo, v.y());
            hi = std::max(hi, v.y());
        }
        const double width = hi - lo;
        scene.addPart(strip, {0, 0, 0});
        scene.addPart(strip, {0, width + 1e-6, 0});  // alongside, edge to edge
        scene.addPart(strip, {10, -20, 90});         // across both
        QVERIFY(!PartStacking::overlap(scene.parts[0], scene.parts[1]));
        QVERIFY(PartStacking::overlap(scene.parts[0], scene.parts[2]));
        QVERIFY(PartStacking::overlap(scene.parts[2], scene.parts[1]));
        PartStacking::settle(scene.parts, 3);
        QCOMPARE(scene.parts[0].base_height_mm, 0.0);
        QCOMPARE(scene.parts[1].base_height_mm, 0.0);
        QCOMPARE(scene.parts[2].base_height_mm, strip->thickness_mm);
        // A fourth laid along the third rests two thicknesses up.
        scene.addPart(strip, {10.5, -20, 90});
        PartStacking::settle(scene.parts, 4);
        QCOMPARE(scene.parts[3].base_height_mm, 2 * strip->thickness_mm);
        // The one across taken away (laid far off): the fourth comes down onto the first two.
        scene.parts[2].pose = {500, 500, 0};
        PartStacking::settle(scene.parts, 3);
        QCOMPARE(scene.parts[2].base_height_mm, 0.0);
        QCOMPARE(scene.parts[3].base_height_mm, strip->thickness_mm);
    }
};

QTEST_MAIN(StudioSceneEditTest)
#include "StudioSceneEditTest.moc"

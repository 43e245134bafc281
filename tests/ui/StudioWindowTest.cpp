// VisGuide Studio end to end through its real widgets (issue 5): QTest key and mouse events on
// the main window over the simulated sample cell, QSignalSpy on the session, the database checked
// on disk. Screenshots of every page go to VISGUIDE_BINARY_DIR/screenshots/ for review.
#include <QAbstractButton>
#include <QAbstractItemModelTester>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QShortcut>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QTreeView>
#include <QUndoStack>
#include <QtTest>

#include "BatchRunJob.h"
#include "CalibrationJob.h"
#include "StudioSession.h"
#include "cellfile/CellDescription.h"
#include "models/ClassTreeModel.h"
#include "store/ModelDatabase.h"
#include "widgets/CalibrationPage.h"
#include "widgets/CameraView.h"
#include "widgets/GripperPanel.h"
#include "widgets/JogKeyGate.h"
#include "widgets/MainWindow.h"
#include "widgets/ModelLibraryWidget.h"
#include "widgets/RunPage.h"
#include "widgets/TeachBox.h"
#include "widgets/TeachFlowWidget.h"

using namespace visguide;
using namespace visguide::ui;

class StudioWindowTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::unique_ptr<StudioSession> s_;
    std::unique_ptr<MainWindow> w_;

    void shot(const QString& page, const QString& name = QString()) {
        const QString dir = QStringLiteral(VISGUIDE_BINARY_DIR) + "/screenshots";
        QDir().mkpath(dir);
        w_->showPage(page);
        QCoreApplication::processEvents();
        QVERIFY(w_->grab().save(dir + "/studio-" + (name.isEmpty() ? page : name) + ".png"));
    }
    void typeMove(const QString& loc) {
        QLineEdit* e = w_->teachBox()->moveEdit();
        e->setFocus();
        e->clear();
        QTest::keyClicks(e, loc);
        QTest::keyClick(e, Qt::Key_Return);
        w_->cameraView()->setFocus();  // the jog keys go to the window, not the line edit
    }
    void press(Qt::Key key, int times) {
        for (int i = 0; i < times; ++i) QTest::keyClick(w_.get(), key);
    }
    void setStep(double mm) {
        QComboBox* b = w_->teachBox()->stepBox();
        b->setCurrentIndex(b->findData(mm));
        QCOMPARE(w_->teachBox()->stepSize(), mm);
    }
    // Whether w is shown whole: visible, and its rectangle inside every ancestor's up to the
    // window (a scroll area's viewport included), so that nothing of it is cut off.
    static bool shownWhole(const QWidget* w, QString* why) {
        if (!w->isVisible()) {
            *why = w->objectName() + " hidden";
            return false;
        }
        // Its own text is not cut either: a label that does not wrap and a button get at least the
        // width their text needs.
        const auto* label = qobject_cast<const QLabel*>(w);
        const auto* button = qobject_cast<const QAbstractButton*>(w);
        const int need = button ? w->fontMetrics().horizontalAdvance(button->text()) + 8
                         : label && !label->wordWrap() ? w->minimumSizeHint().width()
                                                       : 0;
        if (w->width() < need) {
            *why = QStringLiteral("%1 is %2 px wide, its text needs %3")
                       .arg(w->objectName())
                       .arg(w->width())
                       .arg(need);
            return false;
        }
        for (const QWidget* a = w->parentWidget(); a; a = a->parentWidget()) {
            const QRect r(w->mapTo(a, QPoint(0, 0)), w->size());
            if (!a->rect().contains(r)) {
                *why = QStringLiteral("%1 %2,%3 %4x%5 outside %6 (%7 %8x%9)")
                           .arg(w->objectName())
                           .arg(r.x())
                           .arg(r.y())
                           .arg(r.width())
                           .arg(r.height())
                           .arg(a->objectName(), a->metaObject()->className())
                           .arg(a->width())
                           .arg(a->height());
                return false;
            }
            if (a->isWindow()) break;
        }
        return true;
    }
    void checkLayoutAt(int width, int height) {
        w_->showPage("teach");
        // As an operator sizes the window: from a larger one down to this size.
        w_->resize(width + 320, height + 200);
        QTRY_COMPARE(w_->size(), QSize(width + 320, height + 200));
        w_->resize(width, height);
        QTRY_COMPARE(w_->size(), QSize(width, height));
        QCoreApplication::processEvents();
        // No dock's content is narrower than it needs: nothing clipped or scrolled sideways.
        for (QDockWidget* d : w_->findChildren<QDockWidget*>()) {
            if (!d->isVisible()) continue;
            auto* scroll = qobject_cast<QScrollArea*>(d->widget());
            QVERIFY(scroll);
            const int need = scroll->widget()->minimumSizeHint().width();
            qInfo("%dx%d %s: content needs %d x %d px, has %d x %d", width, height,
                  qPrintable(d->objectName()), need, scroll->widget()->minimumSizeHint().height(),
                  scroll->viewport()->width(), scroll->viewport()->height());
            QVERIFY2(need <= scroll->viewport()->width(), qPrintable(d->objectName()));
            QVERIFY(!scroll->horizontalScrollBar()->isVisible());
        }
        // The controls an operator teaches with are all on screen at once.
        const QList<QWidget*> keys = {
            w_->teachBox()->gripperButton(),      w_->teachBox()->hereButton(),
            w_->teachBox()->safeButton(),         w_->teachBox()->setSafeButton(),
            w_->teachBox()->jogButton(0, false),  w_->teachBox()->jogButton(3, true),
            w_->teachBox()->locationLabel(),      w_->teachBox()->moveEdit(),
            w_->teachBox()->jogKeysIndicator(),   w_->gripperPanel()->teachButton(),
            w_->gripperPanel()->classBox(),       w_->gripperPanel()->gsLabel(3),
            w_->gripperPanel()->clearIndicator(), w_->teachFlow()->placeButton(),
            w_->teachFlow()->nextLabel(),         w_->jogKeysIndicator()};
        for (QWidget* k : keys) {
            QString why;
            QVERIFY2(shownWhole(k, &why),
                     qPrintable(QStringLiteral("%1x%2: %3").arg(width).arg(height).arg(why)));
        }
        qInfo("%dx%d camera view %dx%d", width, height, w_->cameraView()->width(),
              w_->cameraView()->height());
        QVERIFY(w_->cameraView()->width() >= 320);
    }

    bool indicatorGreen() const {
        return w_->gripperPanel()->clearIndicator()->property("clear").toBool();
    }

  private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);  // QSettings away from the user's
        // Settings of this run only: the pages remember what a run chose (jog step, conveyor
        // settings), and a previous run's choices must not change this one.
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir_.filePath("config"));
        QVERIFY(dir_.isValid());
        s_ = std::make_unique<StudioSession>(dir_.filePath("models.db"));
        w_ = std::make_unique<MainWindow>(s_.get());
        w_->resize(1280, 800);  // the README's screenshots show this size
        w_->show();
        QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
        shot("teach");
    }

    // Issue 13: the tool starts in view (the fingerprints are measured, not "clearance inf"); the
    // steps are numbered 1..N in the order the buttons are used; the Fingers box offers only what
    // the engine supports.
    void start_toolInView_stepsInOrder_twoFingersOnly_issue13() {
        const ClearGripState st = s_->clearGrip();
        QCOMPARE(st.fingers.size(), 2);
        for (const auto& f : st.fingers) {
            QVERIFY(f.visible);
            QVERIFY2(std::isfinite(f.clearance_mm), qPrintable(QString::number(f.clearance_mm)));
        }
        const QRectF image(0, 0, s_->cameraImage().width(), s_->cameraImage().height());
        const QPointF tool =
            s_->baseToPixel({s_->here().translation().x(), s_->here().translation().y()});
        QVERIFY(image.contains(tool));

        QListWidget* steps = w_->teachFlow()->stepList();
        int expected = 1;
        for (int i = 0; i < steps->count(); ++i) {
            const QRegularExpressionMatch m =
                QRegularExpression(QStringLiteral("^\\W*(\\d+)\\. ")).match(steps->item(i)->text());
            if (!m.hasMatch()) {
                QCOMPARE(i, steps->count() - 1);  // only "Grip taught" at the end is unnumbered
                continue;
            }
            QCOMPARE(m.captured(1).toInt(), expected++);
        }
        QCOMPARE(expected, 14);  // 1-12 of section 4, 13 the store

        QComboBox* fingers = w_->gripperPanel()->fingersBox();
        QCOMPARE(fingers->count(), 1);
        QCOMPARE(fingers->itemData(0).toInt(), 2);
        // Another count through the session is refused in one line, not an internal error.
        QSignalSpy refused(s_.get(), &StudioSession::refused);
        GripperSettings g = s_->gripper();
        g.fingers = 3;
        s_->changeGripper(g);
        QCOMPARE(s_->gripper().fingers, 2);
        QCOMPARE(refused.count(), 1);
        QVERIFY(!refused.first().first().toString().contains("fingerprintsInVis"));
        QVERIFY(!refused.first().first().toString().contains('\n'));
        QVERIFY(s_->clearGrip().reason.isEmpty() ||
                !s_->clearGrip().reason.contains("fingerprintsInVis"));
    }

    void teach_placeJogCloseTeach_storesGsmInDatabase() {
        // Place a new LIG strip with Ctrl-click in the camera view, at a free spot.
        w_->teachFlow()->shapeBox()->setCurrentText("LIG");
        const QPointF uv = s_->baseToPixel({360, -70});
        const QPoint at = w_->cameraView()->pixelToWidget(uv).toPoint();
        const int parts = int(s_->scene().parts.size());
        QTest::mouseClick(w_->cameraView(), Qt::LeftButton, Qt::ControlModifier, at);
        QCOMPARE(int(s_->scene().parts.size()), parts + 1);
        const PlanarPose placed = s_->scene().parts.back().pose;  // where the click put it
        QVERIFY(qAbs(placed.x - 360) < 1.5 && qAbs(placed.y + 70) < 1.5);
        QCOMPARE(s_->teachStep(), TeachStep::JogToGrasp);
        QVERIFY(w_->teachFlow()->nextLabel()->text().contains("Jog"));

        // MOVE above it, tool along the strip, then jog down with the teach box keys.
        // 40 mm above the cell's table, then 38 mm down: the tool point 2 mm above it.
        const double above = s_->scene().table_z + 40, grasp_z = s_->scene().table_z + 2;
        typeMove(QStringLiteral("%1, %2, %3, 0, 180, 180")
                     .arg(placed.x, 0, 'f', 3)
                     .arg(placed.y, 0, 'f', 3)
                     .arg(above, 0, 'f', 3));
        QVERIFY(qAbs(s_->here().translation().z() - above) < 1e-6);
        setStep(10.0);
        press(Qt::Key_PageDown, 3);
        setStep(1.0);
        press(Qt::Key_PageDown, 8);
        QVERIFY2(qAbs(s_->here().translation().z() - grasp_z) < 1e-6,
                 qPrintable(QString::number(s_->here().translation().z())));
        QVERIFY(w_->teachBox()->locationLabel()->text().contains(QString::number(grasp_z, 'f', 2)));

        // CLOSE: CLOSEI / OPENI / CLOSEI.
        QSignalSpy gripper(s_.get(), &StudioSession::gripperStateChanged);
        QTest::keyClick(w_.get(), Qt::Key_Space);
        QCOMPARE(gripper.count(), 1);
        QVERIFY(s_->gripperClosed());
        QCOMPARE(s_->teachStep(), TeachStep::RecordHere);  // 2 and 3 ticked
        QListWidget* steps = w_->teachFlow()->stepList();
        QVERIFY(steps->item(2)->text().startsWith(QStringLiteral("\u2713 3.")));
        QVERIFY(!steps->item(3)->text().startsWith(QStringLiteral("\u2713")));
        // "Teach grip" waits for HERE and says so in one line; it does no HERE of its own.
        GripperPanel* panel = w_->gripperPanel();
        QVERIFY(!panel->teachButton()->isEnabled());
        QVERIFY2(panel->teachHint()->text().contains("HERE"),
                 qPrintable(panel->teachHint()->text()));
        QVERIFY(!s_->ptRob().has_value());
        QVERIFY(!s_->teachGrip());
        QVERIFY(!s_->ptRob().has_value());

        // HERE ticks step 4.
        QTest::keyClick(w_.get(), Qt::Key_H);
        QVERIFY(s_->ptRob().has_value());
        QVERIFY(s_->ptRob()->isApprox(s_->here(), 1e-9, 1e-9));
        QCOMPARE(s_->teachStep(), TeachStep::MoveAway);
        QVERIFY(steps->item(3)->text().startsWith(QStringLiteral("\u2713 4. HERE")));
        QVERIFY2(panel->teachButton()->isEnabled(), qPrintable(panel->teachHint()->text()));
        QVERIFY(panel->teachHint()->text().isEmpty());
        const Location pt_rob = *s_->ptRob();

        // The clear-grip test is ok and Gs_m is shown.
        QVERIFY2(indicatorGreen(), qPrintable(s_->clearGrip().reason));
        QCOMPARE(w_->gripperPanel()->clearIndicator()->text(), QStringLiteral("CLEAR"));
        double shown[4];
        for (int i = 0; i < 4; ++i) {
            bool ok = false;
            shown[i] = w_->gripperPanel()->gsLabel(i)->text().toDouble(&ok);
            QVERIFY2(ok, qPrintable(w_->gripperPanel()->gsLabel(i)->text()));
        }
        // The tool is over the part's true centroid; C is seen on the part's top face, 3.5 mm
        // above the calibrated table plane, so parallax (r * 3.5 / 800 ~ 0.5 mm here, 114 mm off
        // the optical axis) shifts it. The bound is that parallax plus a pixel.
        QVERIFY2(std::hypot(shown[0], shown[1]) < 0.75,
                 qPrintable(QStringLiteral("x_off %1 y_off %2").arg(shown[0]).arg(shown[1])));
        QVERIFY(qAbs(shown[3] - 2.0) < 0.05);  // 2 mm above the table
        shot("teach-clear");

        // Teach grip.
        w_->gripperPanel()->classBox()->setEditText("LIG");
        QSignalSpy taught(s_.get(), &StudioSession::gripTaught);
        QTest::mouseClick(w_->gripperPanel()->teachButton(), Qt::LeftButton);
        QCOMPARE(taught.count(), 1);
        QCOMPARE(s_->teachStep(), TeachStep::Done);
        for (int i = 0; i < steps->count(); ++i)
            QVERIFY(steps->item(i)->text().startsWith(QStringLiteral("\u2713")));

        // Stored, on disk, with what was displayed.
        const ModelDatabase db =
            ModelDatabase::open(dir_.filePath("models.db").toStdString(), OpenMode::MustExist);
        const auto rec = db.loadClass("LIG");
        QVERIFY(rec.has_value());
        QCOMPARE(int(rec->grips.size()), 1);
        const GraspStyle& gs = rec->grips[0].gs;
        QVERIFY(qAbs(gs.x_off - shown[0]) < 0.006);
        QVERIFY(qAbs(gs.y_off - shown[1]) < 0.006);
        QVERIFY(qAbs(gs.rz_off - shown[2]) < 0.006);
        QVERIFY(qAbs(gs.z_off - shown[3]) < 0.006);
        QCOMPARE(rec->grips[0].opening_mm, s_->cellDescription().gripper.opening_mm);
        QCOMPARE(int(rec->grips[0].fingers.size()), 2);
        QVERIFY(rec->grips[0].pt_rob.isApprox(pt_rob, 1e-9, 1e-9));  // the operator's HERE
        QVERIFY(!rec->model_json.empty());
        QVERIFY(w_->teachFlow()->nextLabel()->text().contains("stored"));
        shot("teach-done");
    }

    // Issue 13: a key must never move the robot unless the operator is in the teach box or the
    // camera view (or has switched "jog keys everywhere" on); every other widget keeps its keys.
    void keys_outsideTeachBoxAndCameraView_doNotMoveRobot_issue13() {
        w_->showPage("library");
        QTreeView* tree = w_->library()->view();
        QVERIFY(tree->model()->rowCount() >= 1);
        tree->setCurrentIndex(tree->model()->index(0, 0));
        tree->setFocus();
        QTRY_COMPARE(QApplication::focusWidget(), static_cast<QWidget*>(tree));
        JogKeyGate* gate = w_->teachBox()->jogKeys();
        QVERIFY(!gate->isLive());
        QCOMPARE(w_->jogKeysIndicator()->property("live").toBool(), false);
        QCOMPARE(w_->teachBox()->jogKeysIndicator()->property("live").toBool(), false);

        const auto q0 = s_->joints();
        const bool closed0 = s_->gripperClosed();
        const auto here0 = s_->ptRob();
        QSignalSpy moved(s_.get(), &StudioSession::robotMoved);
        QSignalSpy gripper(s_.get(), &StudioSession::gripperStateChanged);
        const QModelIndex before = tree->currentIndex();
        QTest::keyClick(tree, Qt::Key_Down);  // the tree's own key: the selection moves
        QVERIFY(tree->currentIndex() != before);
        for (Qt::Key k :
             {Qt::Key_Up, Qt::Key_PageDown, Qt::Key_PageUp, Qt::Key_Comma, Qt::Key_Period,
              Qt::Key_Left, Qt::Key_Right, Qt::Key_Space, Qt::Key_H, Qt::Key_S})
            QTest::keyClick(tree, k);
        QCOMPARE(moved.count(), 0);
        QCOMPARE(gripper.count(), 0);
        QVERIFY(s_->joints() == q0);
        QCOMPARE(s_->gripperClosed(), closed0);
        QCOMPARE(s_->ptRob().has_value(), here0.has_value());

        // A focused button keeps Space: it is clicked, the gripper is not toggled.
        tree->setCurrentIndex(QModelIndex());  // so that Rename has nothing to do
        QPushButton* button = w_->library()->renameButton();
        button->setFocus();
        QTRY_COMPARE(QApplication::focusWidget(), static_cast<QWidget*>(button));
        QSignalSpy clicked(button, &QPushButton::clicked);
        QTest::keyClick(button, Qt::Key_Space);
        QCOMPARE(clicked.count(), 1);
        QTest::keyClick(button, Qt::Key_Right);
        QCOMPARE(gripper.count(), 0);
        QCOMPARE(moved.count(), 0);
        QVERIFY(s_->joints() == q0);

        // The MOVE line edit of the teach box keeps its keys too: typing never jogs.
        QLineEdit* edit = w_->teachBox()->moveEdit();
        edit->setFocus();
        QTRY_COMPARE(QApplication::focusWidget(), static_cast<QWidget*>(edit));
        QVERIFY(!gate->isLive());
        QTest::keyClicks(edit, "1, 2");
        QTest::keyClick(edit, Qt::Key_Left);
        QTest::keyClick(edit, Qt::Key_PageDown);
        QCOMPARE(edit->text(), QStringLiteral("1, 2"));
        QCOMPARE(moved.count(), 0);
        QCOMPARE(gripper.count(), 0);
        edit->clear();

        // The camera view with focus: the keys are live, shown so, and an arrow jogs.
        w_->teachBox()->modeBox()->setCurrentIndex(0);
        setStep(1.0);
        w_->cameraView()->setFocus();
        QTRY_VERIFY(gate->isLive());
        QCOMPARE(w_->jogKeysIndicator()->property("live").toBool(), true);
        QCOMPARE(w_->teachBox()->jogKeysIndicator()->property("live").toBool(), true);
        QVERIFY(w_->jogKeysIndicator()->isVisible());
        const double x0 = s_->here().translation().x();
        QTest::keyClick(w_->cameraView(), Qt::Key_Right);
        QCOMPARE(moved.count(), 1);
        QVERIFY(qAbs(s_->here().translation().x() - x0 - 1.0) < 1e-6);
        QVERIFY(s_->joints() != q0);

        // So does the teach box itself, once clicked (its buttons take no focus of their own).
        tree->setFocus();
        QTRY_VERIFY(!gate->isLive());
        QTest::mouseClick(w_->teachBox()->jogButton(0, false), Qt::LeftButton);
        QTRY_VERIFY(gate->isLive());
        QCOMPARE(moved.count(), 2);
        QVERIFY(qAbs(s_->here().translation().x() - x0) < 1e-6);

        // "Jog keys everywhere": live on the focused button too, off again when switched off.
        button->setFocus();
        QTRY_VERIFY(!gate->isLive());
        QTest::mouseClick(w_->teachBox()->jogKeysToggle(), Qt::LeftButton);
        QVERIFY(gate->everywhere());
        QVERIFY(gate->isLive());
        QTest::keyClick(button, Qt::Key_Right);
        QCOMPARE(moved.count(), 3);
        QTest::mouseClick(w_->teachBox()->jogKeysToggle(), Qt::LeftButton);
        QVERIFY(!gate->everywhere());
        button->setFocus();
        QTRY_VERIFY(!gate->isLive());
        QTest::keyClick(button, Qt::Key_Left);
        QCOMPARE(moved.count(), 3);
        w_->cameraView()->setFocus();
        w_->showPage("teach");
    }

    // Issue 13: "Teach grip" needs the gripper closed, and says so in one line.
    void teach_withGripperOpen_isRefusedInOneLine_issue13() {
        const Eigen::Vector2d c = s_->calibration().pixelToBase(s_->calibration().imageCentre());
        typeMove(QStringLiteral("%1, %2, %3, 0, 180, 150")
                     .arg(c.x(), 0, 'f', 3)
                     .arg(c.y(), 0, 'f', 3)
                     .arg(s_->scene().table_z + 2, 0, 'f', 3));
        QVERIFY(!s_->gripperClosed());
        QTest::keyClick(w_->cameraView(), Qt::Key_H);  // HERE with the gripper open: no tick
        QVERIFY(s_->teachStep() != TeachStep::MoveAway);
        GripperPanel* panel = w_->gripperPanel();
        QVERIFY(!panel->teachButton()->isEnabled());
        QVERIFY2(panel->teachHint()->text().contains("Close the gripper"),
                 qPrintable(panel->teachHint()->text()));
        QSignalSpy refused(s_.get(), &StudioSession::refused);
        const int grips = s_->classes().isEmpty() ? 0 : s_->classes().first().grips.size();
        QTest::keyClick(w_->cameraView(), Qt::Key_T, Qt::ControlModifier);
        QVERIFY(!s_->teachGrip());
        QCOMPARE(refused.count(), 1);
        QVERIFY(!refused.first().first().toString().contains('\n'));
        QCOMPARE(s_->classes().isEmpty() ? 0 : s_->classes().first().grips.size(), grips);
        // Close, HERE, then jog: pt.rob is stale, step 4 again.
        QTest::keyClick(w_->cameraView(), Qt::Key_Space);
        QTest::keyClick(w_->cameraView(), Qt::Key_H);
        QCOMPARE(s_->teachStep(), TeachStep::MoveAway);
        QTest::keyClick(w_->cameraView(), Qt::Key_Up);
        QCOMPARE(s_->teachStep(), TeachStep::RecordHere);
        QVERIFY(!panel->teachButton()->isEnabled());
        QTest::keyClick(w_->cameraView(), Qt::Key_Down);
        QTest::keyClick(w_->cameraView(), Qt::Key_Space);  // OPENI: back to step 3
        QCOMPARE(s_->teachStep(), TeachStep::CloseGripper);
    }

    void teach_fingerOntoNeighbour_turnsRed() {
        // The sample LIG at the image centre (30 deg) with the COIN above it (+y).
        const Eigen::Vector2d c = s_->calibration().pixelToBase(s_->calibration().imageCentre());
        typeMove(QStringLiteral("%1, %2, %3, 0, 180, 150")
                     .arg(c.x(), 0, 'f', 3)
                     .arg(c.y(), 0, 'f', 3)
                     .arg(s_->scene().table_z + 2, 0, 'f', 3));
        QVERIFY2(indicatorGreen(), qPrintable(s_->clearGrip().reason));
        w_->teachBox()->modeBox()->setCurrentIndex(0);
        setStep(10.0);
        QTest::keyClick(w_.get(), Qt::Key_Up);  // world +y, towards the COIN
        QVERIFY(!indicatorGreen());
        QCOMPARE(w_->gripperPanel()->clearIndicator()->text(), QStringLiteral("NOT CLEAR"));
        double minBackground = 1;
        for (const auto& f : s_->clearGrip().fingers)
            minBackground = std::min(minBackground, f.background);
        QVERIFY(minBackground < 0.95);
        QVERIFY(!w_->gripperPanel()->teachButton()->isEnabled());
        // The view draws the overlay finger red too.
        const auto fingers = w_->cameraView()->overlay().fingers;
        QCOMPARE(fingers.size(), 2);
        QVERIFY(!fingers[0].clear || !fingers[1].clear);
        // The reason names the red finger as the panel numbers it: from 1.
        const int red = !fingers[0].clear ? 1 : 2;
        QVERIFY2(s_->clearGrip().reason.startsWith(QStringLiteral("finger %1 ").arg(red)),
                 qPrintable(s_->clearGrip().reason));
        QVERIFY(w_->gripperPanel()
                    ->findChild<QLabel*>("fingerFractions")
                    ->text()
                    .contains(QStringLiteral("finger %1 covers").arg(red)));
        shot("teach-blocked");
    }

    void teach_unreachableJog_isRefusedWithMessage() {
        setStep(50.0);
        const Location before = s_->here();
        QSignalSpy refused(s_.get(), &StudioSession::refused);
        press(Qt::Key_Right, 8);  // +400 mm in x: beyond the arm's reach
        QVERIFY(refused.count() >= 1);
        QVERIFY(w_->teachBox()->findChild<QLabel*>("refusalLabel")->text().contains("refused"));
        QVERIFY(s_->here().translation().x() > before.translation().x());
        QVERIFY(s_->here().translation().x() < 800);
    }

    void library_renameDeleteUndo_andBadImport() {
        w_->showPage("library");
        ModelLibraryWidget* lib = w_->library();
        QAbstractItemModelTester tester(lib->model(),
                                        QAbstractItemModelTester::FailureReportingMode::QtTest);
        QCOMPARE(lib->model()->rowCount(), 1);
        QCOMPARE(lib->model()->rowCount(lib->model()->index(0, 0)), 1);  // grip 1 under LIG

        // Rename in place: button, type, Enter.
        lib->selectClass("LIG");
        QTest::mouseClick(lib->renameButton(), Qt::LeftButton);
        QLineEdit* editor = lib->view()->findChild<QLineEdit*>();
        QVERIFY(editor);
        editor->selectAll();
        QTest::keyClicks(editor, "STRIP5");
        QTest::keyClick(editor, Qt::Key_Return);
        QTRY_VERIFY(s_->hasClass("STRIP5"));
        QVERIFY(!s_->hasClass("LIG"));

        // Delete, then Ctrl+Z brings it back with its grip.
        lib->selectClass("STRIP5");
        QTest::mouseClick(lib->deleteButton(), Qt::LeftButton);
        QVERIFY(!s_->hasClass("STRIP5"));
        QCOMPARE(lib->model()->rowCount(), 0);
        QTest::keyClick(w_.get(), Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(s_->hasClass("STRIP5"));
        QCOMPARE(lib->model()->rowCount(lib->model()->indexOfClass("STRIP5")), 1);
        s_->undoStack()->undo();  // and the rename
        QVERIFY(s_->hasClass("LIG"));

        // Export and import round trip; a bad file gives a message, not a crash.
        lib->selectClass("LIG");
        QVERIFY(lib->exportSelected(dir_.filePath("lig.json")));
        QFile bad(dir_.filePath("bad.json"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("{\"format\": \"visguide-class\", \"version\": 1, \"name\": 12");
        bad.close();
        QVERIFY(!lib->importFile(dir_.filePath("bad.json")));
        QVERIFY(lib->messageLabel()->text().startsWith("Import failed"));
        QVERIFY(lib->messageLabel()->text().contains("bad.json"));
        QVERIFY(!lib->importFile(dir_.filePath("missing.json")));
        QVERIFY(lib->messageLabel()->text().startsWith("Import failed"));
        QCOMPARE(lib->model()->rowCount(), 1);
        shot("library");
    }

    // Issue 13: at 1280x800 and 1024x700 the docks fit their content and the key controls are
    // on screen; the camera view keeps half the window at 1280x800.
    void layout_fitsAt1280x800And1024x700_issue13() {
        const QSize before = w_->size();
        checkLayoutAt(1280, 800);
        if (QTest::currentTestFailed()) return;
        QVERIFY2(w_->cameraView()->width() >= 1280 / 2,
                 qPrintable(QString::number(w_->cameraView()->width())));
        shot("teach", "layout-1280x800");
        checkLayoutAt(1024, 700);
        if (QTest::currentTestFailed()) return;
        // A bad MOVE's error is shown whole: in the teach box, wrapped within the window, and in
        // the log.
        TeachBox* box = w_->teachBox();
        box->moveEdit()->setFocus();
        QTest::keyClicks(box->moveEdit(), "450, 0, 150, 0, 180, nonsense");
        QTest::keyClick(box->moveEdit(), Qt::Key_Return);
        QLabel* refusal = box->refusalLabel();
        QVERIFY(refusal->text().startsWith("Not a location"));
        QCoreApplication::processEvents();
        QString why;
        QVERIFY2(shownWhole(refusal, &why), qPrintable(why));
        QVERIFY2(refusal->heightForWidth(refusal->width()) <= refusal->height(),
                 qPrintable(refusal->text()));
        QVERIFY(w_->messageLog()->toPlainText().contains(refusal->text()));
        // An unreachable one too.
        box->moveEdit()->clear();
        QTest::keyClicks(box->moveEdit(), "2000, 0, 150, 0, 180, 0");
        QTest::keyClick(box->moveEdit(), Qt::Key_Return);
        QCoreApplication::processEvents();
        QVERIFY(refusal->text().startsWith("Move refused"));
        QVERIFY2(shownWhole(refusal, &why), qPrintable(why));
        QVERIFY2(refusal->heightForWidth(refusal->width()) <= refusal->height(),
                 qPrintable(refusal->text()));
        QVERIFY(w_->messageLog()->toPlainText().contains(refusal->text()));
        box->moveEdit()->clear();
        w_->cameraView()->setFocus();
        shot("teach", "layout-1024x700");
        w_->resize(before);
        QTRY_COMPARE(w_->size(), before);
    }

    // Issue 13: import is on the undo stack; Ctrl+Z after an import removes the imported class
    // and the database and the stack stay in step ("Undo delete failed: ... already has a
    // class" before).
    void library_importUndoRedo_databaseAndStackInStep_issue13() {
        ModelLibraryWidget* lib = w_->library();
        w_->showPage("library");
        QVERIFY(s_->hasClass("LIG"));
        QVERIFY(QFile::exists(dir_.filePath("lig.json")));
        lib->selectClass("LIG");
        QTest::mouseClick(lib->deleteButton(), Qt::LeftButton);
        QVERIFY(!s_->hasClass("LIG"));
        const int count = s_->undoStack()->count();
        QVERIFY(lib->importFile(dir_.filePath("lig.json")));
        QVERIFY(s_->hasClass("LIG"));
        QCOMPARE(s_->undoStack()->count(), count + 1);
        QCOMPARE(lib->model()->rowCount(), 1);

        QSignalSpy messages(s_.get(), &StudioSession::message);
        w_->cameraView()->setFocus();
        QTest::keyClick(w_.get(), Qt::Key_Z, Qt::ControlModifier);  // undo the import
        QVERIFY(!s_->hasClass("LIG"));
        QCOMPARE(lib->model()->rowCount(), 0);
        QTest::keyClick(w_.get(), Qt::Key_Z, Qt::ControlModifier);  // undo the delete
        QVERIFY(s_->hasClass("LIG"));
        QCOMPARE(int(s_->database().loadClass("LIG")->grips.size()), 1);
        for (const auto& m : messages)
            QVERIFY2(!m.first().toString().contains("failed"), qPrintable(m.first().toString()));

        s_->undoStack()->redo();  // delete again
        QVERIFY(!s_->hasClass("LIG"));
        s_->undoStack()->redo();  // import again, the same record
        QVERIFY(s_->hasClass("LIG"));
        QCOMPARE(int(s_->database().loadClass("LIG")->grips.size()), 1);
        QCOMPARE(s_->undoStack()->index(), s_->undoStack()->count());
        for (const auto& m : messages)
            QVERIFY2(!m.first().toString().contains("failed"), qPrintable(m.first().toString()));
        // A second import of the same class is refused and puts nothing on the stack.
        QVERIFY(!lib->importFile(dir_.filePath("lig.json")));
        QCOMPARE(s_->undoStack()->count(), count + 1);
    }

    // Issue 13: a Help menu with the shortcut list (from the actions) and About; the title shows
    // the open database.
    void help_shortcutListAboutAndTitle_issue13() {
        QVERIFY2(w_->windowTitle().contains("models.db"), qPrintable(w_->windowTitle()));
        QVERIFY(w_->menuBar()->findChild<QMenu*>("helpMenu"));
        w_->findChild<QAction*>("shortcutsAction")->trigger();
        auto* dialog = w_->findChild<QDialog*>("shortcutDialog");
        QVERIFY(dialog && dialog->isVisible());
        auto* table = dialog->findChild<QTableWidget*>("shortcutTable");
        QVERIFY(table);
        QMultiMap<QString, QString> rows;
        for (int r = 0; r < table->rowCount(); ++r)
            rows.insert(table->item(r, 0)->text(), table->item(r, 1)->text());
        QCOMPARE(table->rowCount(), w_->shortcutList().size());
        for (const JogKeyGate::Entry& e : w_->teachBox()->jogKeys()->shortcuts())
            QVERIFY2(rows.values(e.shortcut->key().toString(QKeySequence::NativeText))
                         .join('|')
                         .contains(e.what),
                     qPrintable(e.what));
        QVERIFY(rows.value("Space").contains("gripper"));
        QVERIFY(rows.value("Ctrl+Z").contains("Undo"));
        QVERIFY(rows.value("Ctrl+T").contains("Teach grip"));
        QVERIFY(rows.contains("Left") && rows.contains("PgDown"));
        dialog->close();

        w_->findChild<QAction*>("teachGuideAction")->trigger();
        auto* guide = w_->findChild<QMessageBox*>("teachGuide");
        QVERIFY(guide && guide->isVisible());
        QVERIFY(guide->text().contains("HERE pt.rob") && guide->text().contains("VLOCATE"));
        guide->close();
        w_->findChild<QAction*>("aboutAction")->trigger();
        auto* about = w_->findChild<QMessageBox*>("aboutBox");
        QVERIFY(about && about->isVisible());
        QVERIFY(about->text().contains("VisGuide Studio"));
        about->close();

        QString error;
        QVERIFY2(s_->openDatabase(dir_.filePath("other.db"), &error), qPrintable(error));
        QVERIFY2(w_->windowTitle().contains("other.db"), qPrintable(w_->windowTitle()));
        QVERIFY2(s_->openDatabase(dir_.filePath("models.db"), &error), qPrintable(error));
        QVERIFY(w_->windowTitle().startsWith("models.db"));
        QVERIFY(s_->hasClass("LIG"));
    }

    void calibration_runsOffThreadToCompletion_showsResiduals() {
        w_->showPage("calibration");
        CalibrationPage* page = w_->calibrationPage();
        QSignalSpy progress(page->job(), &CalibrationJob::progress);
        QSignalSpy done(page->job(), &CalibrationJob::finished);
        QTest::mouseClick(page->runButton(), Qt::LeftButton);
        QVERIFY(page->job()->isRunning());  // the GUI thread is free meanwhile
        QVERIFY(page->cancelButton()->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 60000);
        QVERIFY(done.first().first().toBool());
        // CalibrationProcedure: 3 bootstrap points, then the 4 x 3 grid, reported in order.
        QTRY_COMPARE(progress.count(), 15);
        for (int i = 0; i < 15; ++i) {
            QCOMPARE(progress.at(i).at(0).toInt(), i + 1);
            QCOMPARE(progress.at(i).at(1).toInt(), 15);
        }
        QCOMPARE(page->progressBar()->maximum(), 15);
        QCOMPARE(page->progressBar()->value(), page->progressBar()->maximum());
        QCOMPARE(page->residualTable()->rowCount(), 12);
        for (int r = 0; r < 12; ++r)
            QVERIFY(page->residualTable()->item(r, 4)->text().toDouble() < 0.2);
        QVERIFY(page->summaryLabel()->text().contains("RMS"));
        QSignalSpy changed(s_.get(), &StudioSession::calibrationChanged);
        QTest::mouseClick(page->acceptButton(), Qt::LeftButton);
        QCOMPARE(changed.count(), 1);
        shot("calibration");
    }

    void calibration_cancel_keepsCalibrationInUse() {
        CalibrationPage* page = w_->calibrationPage();
        QSignalSpy done(page->job(), &CalibrationJob::finished);
        QSignalSpy changed(s_.get(), &StudioSession::calibrationChanged);
        QTest::mouseClick(page->runButton(), Qt::LeftButton);
        QTest::mouseClick(page->cancelButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 60000);
        QVERIFY(!done.first().first().toBool());
        QVERIFY(page->job()->outcome().cancelled);
        QVERIFY(page->summaryLabel()->text().contains("Cancelled"));
        QCOMPARE(changed.count(), 0);
    }

    void run_randomSceneLocate_showsGripOrWhyNot() {
        w_->showPage("run");
        RunPage* page = w_->runPage();
        QTest::mouseClick(page->sceneButton(), Qt::LeftButton);
        QVERIFY(s_->scene().parts.size() >= 4);
        QSignalSpy finished(s_.get(), &StudioSession::runFinished);
        QTest::mouseClick(page->locateButton(), Qt::LeftButton);
        QCOMPARE(finished.count(), 1);
        const int rows = page->table()->rowCount();
        QVERIFY(rows >= 3);
        for (int r = 0; r < rows; ++r) {
            QCOMPARE(page->table()->item(r, 0)->text(), QStringLiteral("LIG"));
            QVERIFY(!page->table()->item(r, 6)->text().isEmpty());  // a pick, or why none
        }
        QVERIFY(page->summaryLabel()->text().contains("instances located"));
        QCOMPARE(w_->cameraView()->overlay().instances.size(), rows);
        // PickPlanner's per-grip results: the chosen grip is clear and reachable, and every
        // finger the reasons name is finger 1 or 2 of the two-finger gripper.
        const QRegularExpression finger(QStringLiteral("finger (\\d+)"));
        for (const RunInstance& r : s_->lastRun()) {
            QVERIFY(!r.tried.isEmpty());
            if (r.grip > 0) {
                QVERIFY(r.pick.has_value());
                QVERIFY(r.tried.last().clear && r.tried.last().reachable);
                QCOMPARE(r.tried.last().number, r.grip);
            } else {
                QVERIFY(!r.why.isEmpty());
            }
            for (const RunGripTry& t : r.tried) {
                auto it = finger.globalMatch(t.reason + " " + r.why);
                while (it.hasNext()) {
                    const int n = it.next().captured(1).toInt();
                    QVERIFY2(n == 1 || n == 2, qPrintable(t.reason));
                }
            }
        }
        shot("run");
    }

    void run_batchOnWorkerThread_countsWhileGuiStaysLive() {
        RunPage* page = w_->runPage();
        page->batchScenes()->setValue(3);
        QSignalSpy progress(page->batch(), &BatchRunJob::progress);
        QSignalSpy done(page->batch(), &BatchRunJob::finished);
        // A GUI that freezes does not tick: count timer events while the batch runs.
        int ticks = 0;
        QTimer timer;
        connect(&timer, &QTimer::timeout, [&ticks] { ++ticks; });
        timer.start(5);
        QTest::mouseClick(page->batchButton(), Qt::LeftButton);
        QVERIFY(page->batch()->isRunning());
        QVERIFY(page->batchCancelButton()->isEnabled());
        QVERIFY(!page->batchButton()->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 60000);
        timer.stop();
        QVERIFY2(done.first().first().toBool(), qPrintable(page->batch()->outcome().error));
        QCOMPARE(progress.count(), 4);  // 0 of 3 at once, then one per scene
        QCOMPARE(progress.first().at(0).toInt(), 0);
        QCOMPARE(progress.last().at(0).toInt(), 3);
        QVERIFY2(ticks >= 10, qPrintable(QString::number(ticks)));
        const BatchCounters& c = page->batch()->counters();
        qInfo(
            "batch: %d scenes, %d parts, %d located, %d picked, %d no clear grip, %d unreachable, "
            "%.0f ms/scene",
            c.scenes, c.parts, c.located, c.picked, c.no_clear_grip, c.unreachable,
            c.ms / c.scenes);
        QCOMPARE(c.scenes, 3);
        QVERIFY(c.parts >= 3 * 6);  // 6 apart per scene, plus the touching ones that fit
        QVERIFY(c.located > 0 && c.located <= c.parts + 3);
        QCOMPARE(c.picked + c.no_clear_grip + c.unreachable, c.located);
        QVERIFY(c.picked > 0);
        QVERIFY(page->batchLabel()->text().startsWith("Done."));
        QVERIFY(page->batchLabel()->text().contains(QStringLiteral("%1 picked").arg(c.picked)));
        QVERIFY(page->batchButton()->isEnabled());
        shot("run", "run-batch");
    }

    void run_batchCancel_stopsBeforeTheEnd() {
        RunPage* page = w_->runPage();
        page->batchScenes()->setValue(500);
        QSignalSpy progress(page->batch(), &BatchRunJob::progress);
        QSignalSpy done(page->batch(), &BatchRunJob::finished);
        QTest::mouseClick(page->batchButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(progress.count() >= 1, 30000);
        QTest::mouseClick(page->batchCancelButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 30000);
        QVERIFY(!done.first().first().toBool());
        QVERIFY(page->batch()->outcome().cancelled);
        QVERIFY(page->batch()->counters().scenes < 500);
        QVERIFY(page->batchLabel()->text().startsWith("Cancelled"));
    }
};

QTEST_MAIN(StudioWindowTest)
#include "StudioWindowTest.moc"

// StudioSession, the widget-free controller, driven without any window: every state change is a
// signal, refusals carry the reach error, and teaching edits are undoable.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "StudioSession.h"
#include "store/ClassExchange.h"
#include "store/ModelDatabase.h"

using namespace visguide;
using namespace visguide::ui;

class StudioSessionTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::unique_ptr<StudioSession> s_;

  private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        s_ = std::make_unique<StudioSession>(dir_.filePath("models.db"));
    }

    void start_calibratesAndLoadsSampleCell() {
        QCOMPARE(int(s_->scene().parts.size()), 3);
        QVERIFY(s_->calibration().rms_mm < 0.1);
        QVERIFY(qAbs(s_->calibration().mmPerPixel() - 0.25) < 0.005);
        QVERIFY(!s_->cameraImage().isNull());
        // The calibration is stored with the database for the next start.
        QVERIFY(s_->database().calibrationYaml("cam1").has_value());
    }

    void importClass_craftedModelIsRefusedAndNothingStored_issue12() {
        // LIG from the sample database, its model's radius made absurd (1e30 px hung the finder).
        const QString good = dir_.filePath("lig.json"), bad = dir_.filePath("lig_bad.json");
        {
            const ModelDatabase sample = ModelDatabase::open(
                QStringLiteral(VISGUIDE_SAMPLES_DIR "/cell/models.db").toStdString(),
                OpenMode::ReadOnly);
            ClassExchange::exportClass(sample, "LIG", good.toStdString());
        }
        QFile in(good);
        QVERIFY(in.open(QIODevice::ReadOnly));
        QString text = QString::fromUtf8(in.readAll());
        const QRegularExpression radius("\"radius_px\"\\s*:\\s*[-0-9.eE+]+");
        QVERIFY(text.contains(radius));
        text.replace(radius, "\"radius_px\": 1e30");
        QFile out(bad);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(text.toUtf8());
        out.close();
        const auto before = s_->database().classNames().size();
        const int undo_count = s_->undoStack()->count();
        QString error;
        QVERIFY(!s_->importClass(bad, &error));
        QVERIFY2(error.contains("radius"), qPrintable(error));
        QCOMPARE(s_->database().classNames().size(), before);
        QCOMPARE(s_->undoStack()->count(), undo_count);
    }

    void jog_worldX_movesToolByStep() {
        // 90 mm above the cell's table, in view and well inside the z stroke.
        QVERIFY(s_->moveTo(Location::trans(450, 0, s_->scene().table_z + 90, 0, 180, 180)));
        QSignalSpy moved(s_.get(), &StudioSession::robotMoved);
        QSignalSpy clear(s_.get(), &StudioSession::clearGripChanged);
        const double x0 = s_->here().translation().x();
        QVERIFY(s_->jog(JogMode::World, 0, 5.0));
        QCOMPARE(moved.count(), 1);
        QCOMPARE(clear.count(), 1);
        QVERIFY(qAbs(s_->here().translation().x() - x0 - 5.0) < 1e-6);
    }

    void jog_beyondReach_isRefusedWithReason() {
        QSignalSpy refused(s_.get(), &StudioSession::refused);
        const Location before = s_->here();
        QVERIFY(!s_->jog(JogMode::World, 0, 500.0));
        QCOMPARE(refused.count(), 1);
        QVERIFY2(refused.first().first().toString().contains("radius"),
                 qPrintable(refused.first().first().toString()));
        QVERIFY(s_->here().isApprox(before, 1e-9, 1e-9));
    }

    void gripper_closeIsOneCloseiOpeniCloseiAction() {
        QSignalSpy state(s_.get(), &StudioSession::gripperStateChanged);
        s_->toggleGripper();
        QCOMPARE(state.count(), 1);
        QVERIFY(s_->gripperClosed());
        s_->toggleGripper();
        QVERIFY(!s_->gripperClosed());
    }

    void changeGripper_burstMergesIntoOneUndoStep() {
        const GripperSettings start = s_->gripper();
        const int count = s_->undoStack()->count();
        GripperSettings g = start;
        for (double o : {17.0, 18.0, 19.0}) {
            g.opening_mm = o;
            s_->changeGripper(g);
        }
        QCOMPARE(s_->undoStack()->count(), count + 1);
        QCOMPARE(s_->gripper().opening_mm, 19.0);
        s_->undoStack()->undo();
        QVERIFY(s_->gripper() == start);
    }

    void clearGrip_overThePartIsClearAndGivesGsm() {
        // The sample LIG lies at the image centre at 30 deg; the tool along it (roll 150).
        const Eigen::Vector2d c = s_->calibration().pixelToBase(s_->calibration().imageCentre());
        // The tool point 2 mm above the cell's table: at mid-thickness of the 3.5 mm strip.
        QVERIFY(s_->moveTo(Location::trans(c.x(), c.y(), s_->scene().table_z + 2, 0, 180, 150)));
        const ClearGripState st = s_->clearGrip();
        QVERIFY2(st.clear, qPrintable(st.reason));
        QVERIFY(st.gs.has_value());
        QVERIFY(qAbs(st.gs->z_off - 2.0) < 0.05);
        QCOMPARE(st.fingers.size(), 2);
        for (const auto& f : st.fingers) QCOMPARE(f.background, 1.0);
    }

    void teachGrip_needsClosedGripperAndHere_issue13() {
        s_->setCurrentClass("LIG");
        QVERIFY(!s_->gripperClosed());
        QSignalSpy refused(s_.get(), &StudioSession::refused);
        QVERIFY(!s_->teachGrip());
        QVERIFY(refused.last().first().toString().contains("Close the gripper"));
        s_->toggleGripper();
        QCOMPARE(s_->teachStep(), TeachStep::RecordHere);
        QVERIFY(!s_->teachGrip());
        QVERIFY(refused.last().first().toString().contains("HERE"));
        QVERIFY(!s_->ptRob().has_value());  // no hidden HERE
        s_->recordHere();
        QCOMPARE(s_->teachStep(), TeachStep::MoveAway);
        QVERIFY(s_->teachBlocker().isEmpty());
    }

    void teachGrip_thenUndo_removesItFromDatabase() {
        s_->setCurrentClass("LIG");
        QSignalSpy taught(s_.get(), &StudioSession::gripTaught);
        QVERIFY(s_->teachGrip());
        QCOMPARE(taught.count(), 1);
        auto rec = s_->database().loadClass("LIG");
        QVERIFY(rec && rec->grips.size() == 1);
        QCOMPARE(s_->teachStep(), TeachStep::Done);
        const QStringList trace = s_->lastTeachTrace();
        QVERIFY(trace.join('\n').contains("rot_rz"));
        // The trace follows the paper: steps 4 to 12 in order.
        int last = 3;
        for (const QString& line : trace) {
            const QRegularExpressionMatch m = QRegularExpression("^(\\d+)\\.").match(line);
            if (!m.hasMatch()) continue;
            QCOMPARE(m.captured(1).toInt(), last + 1);
            last = m.captured(1).toInt();
        }
        QCOMPARE(last, 12);
        s_->undoStack()->undo();
        QVERIFY(!s_->database().loadClass("LIG").has_value());
        s_->undoStack()->redo();
        QVERIFY(s_->database().loadClass("LIG").has_value());
    }

    void teachGrip_whenNotClear_isRefused() {
        s_->moveToSafe();
        QSignalSpy refused(s_.get(), &StudioSession::refused);
        QVERIFY(!s_->teachGrip());
        QCOMPARE(refused.count(), 1);
    }
};

QTEST_GUILESS_MAIN(StudioSessionTest)
#include "StudioSessionTest.moc"

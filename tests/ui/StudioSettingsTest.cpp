// Remembered settings (issue 13): the teach box's jog step and the conveyor page's run settings
// persist in QSettings between sessions -- chosen through the real widgets, read back by new
// ones -- and a stored value the Studio would refuse gives the default. The test's settings live
// in a temporary directory under an organisation of their own, never in the user's.
#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "StudioSession.h"
#include "StudioSettings.h"
#include "widgets/ConveyorPage.h"
#include "widgets/TeachBox.h"

using namespace visguide;
using namespace visguide::ui;

class StudioSettingsTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString settingsFile_;

    static void typeInto(QAbstractSpinBox* box, const QString& text) {
        box->setFocus();
        box->selectAll();
        QTest::keyClicks(box, text);
        QTest::keyClick(box, Qt::Key_Tab);
    }

  private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        QStandardPaths::setTestModeEnabled(true);
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir_.filePath("config"));
        QCoreApplication::setOrganizationName("VisGuideSettingsTest");
        QCoreApplication::setApplicationName("StudioSettingsTest");
        settingsFile_ = QSettings().fileName();
        QVERIFY2(settingsFile_.startsWith(dir_.path()), qPrintable(settingsFile_));
    }
    void init() { QSettings().clear(); }

    void jogStep_nothingStored_isTheDefault_aStepNotOfferedToo_data() {
        QTest::addColumn<QVariant>("stored");
        QTest::addColumn<double>("expected");
        QTest::newRow("nothing stored") << QVariant() << 5.0;
        QTest::newRow("an offered step") << QVariant(0.5) << 0.5;
        QTest::newRow("a step not offered") << QVariant(7.0) << 5.0;
        QTest::newRow("not a number") << QVariant("fast") << 5.0;
        QTest::newRow("negative") << QVariant(-1.0) << 5.0;
    }
    void jogStep_nothingStored_isTheDefault_aStepNotOfferedToo() {
        QFETCH(QVariant, stored);
        QFETCH(double, expected);
        QSettings s;
        if (stored.isValid()) s.setValue("teachBox/jogStep", stored);
        QCOMPARE(StudioSettings::jogStep(s, {0.1, 0.5, 1, 5, 10, 50}, 5.0), expected);
    }

    void conveyor_roundTrip_keepsEveryField() {
        ConveyorRunRequest r;
        r.parts = 1234;
        r.seed = 77;
        r.belt_speed_mm_s = 250;
        r.touching_share = 0.35;
        r.clear_grip_test = false;
        r.servo = ServoStructure::EndpointClosedLoop;
        r.calib_error_mm = 2.5;
        r.pace = 10;
        QSettings s;
        StudioSettings::setConveyorRequest(s, r);
        const ConveyorRunRequest back = StudioSettings::conveyorRequest(s, {1, 10, 0});
        QCOMPARE(back.parts, 1234);
        QCOMPARE(back.seed, 77u);
        QCOMPARE(back.belt_speed_mm_s, 250.0);
        QCOMPARE(back.touching_share, 0.35);
        QCOMPARE(back.clear_grip_test, false);
        QCOMPARE(int(back.servo), int(ServoStructure::EndpointClosedLoop));
        QCOMPARE(back.calib_error_mm, 2.5);
        QCOMPARE(back.pace, 10.0);
    }

    // An edited settings file: each refused field takes its default, the others are kept.
    void conveyor_refusedField_takesItsDefault_othersKept_data() {
        QTest::addColumn<QString>("key");
        QTest::addColumn<QVariant>("value");
        QTest::newRow("no parts") << "conveyor/parts" << QVariant(0);
        QTest::newRow("too many parts") << "conveyor/parts" << QVariant(5000000);
        QTest::newRow("half a part") << "conveyor/parts" << QVariant(2.5);
        QTest::newRow("stopped belt") << "conveyor/beltSpeed" << QVariant(0.0);
        QTest::newRow("touching above 1") << "conveyor/touchingShare" << QVariant(1.5);
        QTest::newRow("servo unknown") << "conveyor/servo" << QVariant(9);
        QTest::newRow("calibration error") << "conveyor/calibrationError" << QVariant(-3.0);
        QTest::newRow("pace not offered") << "conveyor/pace" << QVariant(3.0);
        QTest::newRow("seed negative") << "conveyor/seed" << QVariant(-4);
        QTest::newRow("belt not a number") << "conveyor/beltSpeed" << QVariant("quick");
    }
    void conveyor_refusedField_takesItsDefault_othersKept() {
        QFETCH(QString, key);
        QFETCH(QVariant, value);
        ConveyorRunRequest r;
        r.parts = 300;
        r.seed = 9;
        r.belt_speed_mm_s = 150;
        r.touching_share = 0.4;
        r.servo = ServoStructure::EndpointClosedLoop;
        r.calib_error_mm = 1;
        r.pace = 1;
        QSettings s;
        StudioSettings::setConveyorRequest(s, r);
        s.setValue(key, value);
        const ConveyorRunRequest back = StudioSettings::conveyorRequest(s, {1, 10, 0});
        const ConveyorRunRequest d;
        QCOMPARE(back.parts, key == "conveyor/parts" ? d.parts : 300);
        QCOMPARE(back.seed, key == "conveyor/seed" ? d.seed : 9u);
        QCOMPARE(back.belt_speed_mm_s, key == "conveyor/beltSpeed" ? d.belt_speed_mm_s : 150.0);
        QCOMPARE(back.touching_share, key == "conveyor/touchingShare" ? d.touching_share : 0.4);
        QCOMPARE(int(back.servo),
                 key == "conveyor/servo" ? int(d.servo) : int(ServoStructure::EndpointClosedLoop));
        QCOMPARE(back.calib_error_mm, key == "conveyor/calibrationError" ? d.calib_error_mm : 1.0);
        QCOMPARE(back.pace, key == "conveyor/pace" ? d.pace : 1.0);
        QVERIFY(back.problem().isEmpty());
    }

    // The operator picks a jog step with the keyboard in the teach box; the next teach box (the
    // next session) starts with it.
    void teachBox_jogStep_chosenByKeyboard_isThereNextSession() {
        QTemporaryDir db;
        StudioSession session(db.filePath("models.db"));
        {
            TeachBox box(&session);
            box.show();
            QVERIFY(QTest::qWaitForWindowExposed(&box));
            QCOMPARE(box.stepSize(), 5.0);  // nothing remembered yet
            // In the teach box the arrows jog: the step is chosen from the box's list.
            QTest::mouseClick(box.stepBox(), Qt::LeftButton);
            QAbstractItemView* list = box.stepBox()->view();
            QTRY_VERIFY(list->isVisible());
            QTest::keyClick(list, Qt::Key_Up);  // 5 -> 1
            QTest::keyClick(list, Qt::Key_Up);  // 1 -> 0.5
            QTest::keyClick(list, Qt::Key_Return);
            QCOMPARE(box.stepSize(), 0.5);
        }
        QSettings().sync();
        TeachBox next(&session);
        QCOMPARE(next.stepSize(), 0.5);
        QVERIFY(QSettings(settingsFile_, QSettings::NativeFormat).contains("teachBox/jogStep"));
    }

    // Every conveyor setting typed or chosen on the page is on the next page.
    void conveyorPage_settingsTyped_areThereNextSession() {
        {
            ConveyorPage page;
            page.show();
            QVERIFY(QTest::qWaitForWindowExposed(&page));
            QCOMPARE(page.request().parts, ConveyorRunRequest().parts);
            typeInto(page.partsBox(), "100000");
            typeInto(page.seedBox(), "12");
            typeInto(page.beltSpeedBox(), "180");
            typeInto(page.touchingBox(), "0.45");
            typeInto(page.calibErrorBox(), "3");
            QTest::mouseClick(page.clearGripBox(), Qt::LeftButton);
            page.servoBox()->setFocus();
            QTest::keyClick(page.servoBox(), Qt::Key_Down);  // EOL -> ECL
            page.paceBox()->setFocus();
            QTest::keyClick(page.paceBox(), Qt::Key_Up);  // fast -> 10x
            QCOMPARE(page.request().parts, 100000);
        }
        ConveyorPage next;
        const ConveyorRunRequest r = next.request();
        QCOMPARE(r.parts, 100000);
        QCOMPARE(r.seed, 12u);
        QCOMPARE(r.belt_speed_mm_s, 180.0);
        QCOMPARE(r.touching_share, 0.45);
        QCOMPARE(r.calib_error_mm, 3.0);
        QCOMPARE(r.clear_grip_test, false);
        QCOMPARE(int(r.servo), int(ServoStructure::EndpointClosedLoop));
        QCOMPARE(r.pace, 10.0);
    }
};

QTEST_MAIN(StudioSettingsTest)
#include "StudioSettingsTest.moc"

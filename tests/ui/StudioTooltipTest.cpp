// Tooltips (issue 13): every control of the teach box and of the gripper panel -- buttons, boxes,
// spin boxes, line edits, and the labels that show a value -- says what it does when the operator
// hovers it; a control's own inner editor counts as the control. The walk finds every such widget
// (a control added later without a tooltip fails it), and a hover shows the tooltip on screen.
#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QHelpEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QToolTip>
#include <QtTest>

#include "StudioSession.h"
#include "widgets/GripperPanel.h"
#include "widgets/MainWindow.h"
#include "widgets/TeachBox.h"

using namespace visguide::ui;

class StudioTooltipTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::unique_ptr<StudioSession> s_;
    std::unique_ptr<MainWindow> w_;

    // The controls inside `page`, with the tooltip the operator sees over each. A combo box's or
    // spin box's inner line edit shows its box's tooltip; a label counts when it shows a value
    // (it has an object name), not when it names the field beside it.
    static QVector<QPair<QWidget*, QString>> controls(QWidget* page) {
        QVector<QPair<QWidget*, QString>> out;
        for (QWidget* w : page->findChildren<QWidget*>()) {
            const bool control = qobject_cast<QAbstractButton*>(w) || qobject_cast<QComboBox*>(w) ||
                                 qobject_cast<QAbstractSpinBox*>(w) ||
                                 qobject_cast<QLineEdit*>(w) ||
                                 (qobject_cast<QLabel*>(w) && !w->objectName().isEmpty());
            if (!control) continue;
            QWidget* shown = w;
            if (qobject_cast<QLineEdit*>(w) && (qobject_cast<QComboBox*>(w->parentWidget()) ||
                                                qobject_cast<QAbstractSpinBox*>(w->parentWidget())))
                shown = w->parentWidget();
            out.push_back({w, shown->toolTip()});
        }
        return out;
    }

  private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(dir_.isValid());
        s_ = std::make_unique<StudioSession>(dir_.filePath("models.db"));
        w_ = std::make_unique<MainWindow>(s_.get());
        w_->resize(1280, 800);
        w_->show();
        QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
    }

    void everyControl_hasATooltip_data() {
        QTest::addColumn<QString>("page");
        QTest::newRow("teach box") << "teachBox";
        QTest::newRow("gripper panel") << "gripperPanel";
    }
    void everyControl_hasATooltip() {
        QFETCH(QString, page);
        QWidget* w = page == "teachBox" ? static_cast<QWidget*>(w_->teachBox())
                                        : static_cast<QWidget*>(w_->gripperPanel());
        const auto found = controls(w);
        // The walk sees the controls the operator uses (a walk that found none would pass).
        QVERIFY2(found.size() >= (page == "teachBox" ? 20 : 12),
                 qPrintable(QString::number(found.size())));
        QStringList missing;
        for (const auto& [control, tip] : found)
            if (tip.trimmed().isEmpty())
                missing << QStringLiteral("%1 (%2)").arg(control->objectName(),
                                                         control->metaObject()->className());
        QVERIFY2(missing.isEmpty(), qPrintable(missing.join(", ")));
    }

    // Hovering shows it: the help event a hover sends puts the control's tooltip on screen.
    void hover_showsTheTooltip() {
        QWidget* here = w_->teachBox()->hereButton();
        QHelpEvent e(QEvent::ToolTip, QPoint(5, 5), here->mapToGlobal(QPoint(5, 5)));
        QApplication::sendEvent(here, &e);
        QTRY_VERIFY(QToolTip::isVisible());
        QCOMPARE(QToolTip::text(), here->toolTip());
        QVERIFY(QToolTip::text().contains("HERE"));
        QToolTip::hideText();
    }
};

QTEST_MAIN(StudioTooltipTest)
#include "StudioTooltipTest.moc"

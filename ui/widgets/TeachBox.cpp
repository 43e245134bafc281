#include "widgets/TeachBox.h"

#include <QComboBox>
#include <QFontMetrics>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QShortcut>
#include <QSpinBox>
#include <QVBoxLayout>

#include "StudioSession.h"
#include "StudioSettings.h"
#include "widgets/JogKeyGate.h"

namespace visguide::ui {

namespace {
const Qt::Key kMinusKeys[4] = {Qt::Key_Left, Qt::Key_Down, Qt::Key_PageDown, Qt::Key_Comma};
const Qt::Key kPlusKeys[4] = {Qt::Key_Right, Qt::Key_Up, Qt::Key_PageUp, Qt::Key_Period};
const char* const kAxisWorld[4] = {"X", "Y", "Z", "RZ"};
const char* const kAxisJoint[4] = {"J1", "J2", "J3", "J4"};
}  // namespace

TeachBox::TeachBox(StudioSession* session, QWidget* parent)
    : QWidget(parent), session_(session), gate_(new JogKeyGate(this)) {
    // Clicking anywhere in the box (a jog button included) puts keyboard focus here, and with
    // it the jog keys.
    setFocusPolicy(Qt::StrongFocus);
    auto* layout = new QVBoxLayout(this);
    layout->setSpacing(4);

    auto* keys = new QHBoxLayout;
    indicator_ = new QLabel;
    indicator_->setObjectName("jogKeysIndicator");
    indicator_->setToolTip(
        tr("The jog, gripper and HERE keys act only while the teach box or the camera view has "
           "keyboard focus, or while \"Jog keys everywhere\" is on."));
    {
        // As wide as its widest text, so that the box does not change width when keys go live.
        QFont bold = indicator_->font();
        bold.setBold(true);
        indicator_->setMinimumWidth(QFontMetrics(bold).horizontalAdvance(tr("JOG KEYS LIVE")) + 12);
    }
    everywhere_ = new QPushButton(tr("Everywhere"));
    everywhere_->setObjectName("jogKeysToggle");
    everywhere_->setCheckable(true);
    everywhere_->setFocusPolicy(Qt::NoFocus);
    everywhere_->setToolTip(
        tr("Jog keys everywhere: the keys jog whatever has focus (text entry excepted)."));
    keys->addWidget(indicator_, 1);
    keys->addWidget(everywhere_);
    layout->addLayout(keys);

    auto* settings = new QGridLayout;
    mode_ = new QComboBox;
    mode_->setObjectName("jogMode");
    mode_->addItems({tr("World"), tr("Tool"), tr("Joint")});
    mode_->setToolTip(tr("Jog mode: world (base) axes, tool axes or single joints (keys 1, 2, 3)"));
    step_ = new QComboBox;
    step_->setObjectName("jogStep");
    const QVector<double> steps = {0.1, 0.5, 1.0, 5.0, 10.0, 50.0};
    for (double s : steps) step_->addItem(QString::number(s), s);
    // The step last chosen (QSettings), 5 the first time.
    step_->setCurrentIndex(step_->findData(StudioSettings::jogStep(QSettings(), steps, 5.0)));
    connect(step_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
        QSettings settings;
        StudioSettings::setJogStep(settings, stepSize());
    });
    step_->setToolTip(
        tr("Jog step per key press or click, in mm (X, Y, Z) or degrees (RZ, joints)"));
    speed_ = new QSpinBox;
    speed_->setObjectName("speed");
    speed_->setRange(1, 100);
    speed_->setSuffix(" %");
    speed_->setValue(session_->speed());
    speed_->setToolTip(tr("Monitor speed (V+ SPEED), percent of the robot's maximum"));
    settings->addWidget(new QLabel(tr("Mode")), 0, 0);
    settings->addWidget(mode_, 0, 1);
    settings->addWidget(new QLabel(tr("Step")), 0, 2);
    settings->addWidget(step_, 0, 3);
    settings->addWidget(new QLabel(tr("Speed")), 1, 0);
    settings->addWidget(speed_, 1, 1);
    settings->setColumnStretch(1, 1);
    settings->setColumnStretch(3, 1);
    layout->addLayout(settings);

    auto* grid = new QGridLayout;
    grid->setSpacing(3);
    for (int a = 0; a < 4; ++a) {
        for (int s = 0; s < 2; ++s) {
            auto* b = new QPushButton;
            b->setObjectName(QStringLiteral("jog%1%2").arg(a).arg(s ? "Plus" : "Minus"));
            b->setAutoRepeat(true);
            b->setFocusPolicy(Qt::NoFocus);
            b->setMinimumWidth(48);
            jog_[a][s] = b;
            grid->addWidget(b, a / 2, (a % 2) * 2 + s);
            connect(b, &QPushButton::clicked, this, [this, a, s] { jog(a, s ? +1 : -1); });
            const QKeySequence seq(s ? kPlusKeys[a] : kMinusKeys[a]);
            b->setToolTip(tr("Jog %1 %2 by one step (key %3)")
                              .arg(QString::fromLatin1(kAxisWorld[a]) + "/" + kAxisJoint[a])
                              .arg(s ? "+" : "-")
                              .arg(seq.toString(QKeySequence::NativeText)));
            auto* key = new QShortcut(seq, this);
            key->setContext(Qt::WindowShortcut);
            connect(key, &QShortcut::activated, b, &QPushButton::click);
            gate_->addShortcut(key,
                               tr("Jog %1/%2 %3").arg(kAxisWorld[a], kAxisJoint[a], s ? "+" : "-"));
        }
    }
    layout->addLayout(grid);

    auto* actions = new QGridLayout;
    actions->setSpacing(3);
    grip_ = new QPushButton;
    grip_->setObjectName("gripperButton");
    grip_->setToolTip(
        tr("Closed: OPENI. Open: CLOSEI, OPENI, CLOSEI, so the part centres between the fingers "
           "instead of being dragged (teach step 3; key Space)"));
    here_ = new QPushButton(tr("HERE"));
    here_->setObjectName("hereButton");
    here_->setToolTip(
        tr("HERE pt.rob: record the tool's location as the grasp (teach step 4; key H)"));
    safe_ = new QPushButton(tr("MOVE safe"));
    safe_->setObjectName("safeButton");
    safe_->setToolTip(tr("Move to the safe point, out of the camera's view (key S)"));
    setSafe_ = new QPushButton(tr("Set safe = here"));
    setSafe_->setObjectName("setSafeButton");
    setSafe_->setToolTip(tr("Make the tool's current location the safe point"));
    actions->addWidget(grip_, 0, 0);
    actions->addWidget(here_, 0, 1);
    actions->addWidget(safe_, 1, 0);
    actions->addWidget(setSafe_, 1, 1);
    layout->addLayout(actions);
    for (QPushButton* b : {grip_, here_, safe_, setSafe_}) {
        b->setFocusPolicy(Qt::NoFocus);
        b->setMinimumWidth(60);
    }

    move_ = new QLineEdit;
    move_->setObjectName("moveEdit");
    move_->setPlaceholderText(tr("MOVE x, y, z, yaw, pitch, roll (Enter)"));
    move_->setToolTip(
        tr("DO MOVE TRANS(x, y, z, yaw, pitch, roll): type a location in mm and "
           "degrees and press Enter"));
    layout->addWidget(move_);
    connect(move_, &QLineEdit::returnPressed, this, [this] {
        refusal_->clear();
        try {
            if (session_->moveTo(Location::parse(move_->text().toStdString()))) move_->clear();
        } catch (const std::exception& e) {
            session_->refuse(tr("Not a location: %1").arg(e.what()));
        }
    });

    joints_ = new QLabel;
    joints_->setObjectName("jointsLabel");
    joints_->setTextFormat(Qt::RichText);
    joints_->setToolTip(tr("Joint positions and their limits"));
    location_ = new QLabel;
    location_->setObjectName("locationLabel");
    location_->setTextFormat(Qt::RichText);
    location_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    location_->setToolTip(tr("The tool's location, x, y, z (mm), yaw, pitch, roll (deg)"));
    layout->addWidget(joints_);
    layout->addWidget(location_);
    // Last, so that a long refusal wraps into the free room below without moving the controls.
    refusal_ = new QLabel;
    refusal_->setObjectName("refusalLabel");
    refusal_->setWordWrap(true);
    refusal_->setStyleSheet("color: #c00000;");
    refusal_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    refusal_->setToolTip(tr("Why the last jog or move was refused (the Log dock keeps them all)"));
    layout->addWidget(refusal_);
    layout->addStretch();

    // The pendant's single keys, gated like the jog keys.
    const struct {
        Qt::Key key;
        QPushButton* button;
        const char* what;
    } single[] = {{Qt::Key_Space, grip_, "CLOSE (CLOSEI, OPENI, CLOSEI) / OPEN the gripper"},
                  {Qt::Key_H, here_, "HERE pt.rob"},
                  {Qt::Key_S, safe_, "MOVE safe"}};
    for (const auto& k : single) {
        auto* sc = new QShortcut(QKeySequence(k.key), this);
        connect(sc, &QShortcut::activated, k.button, &QPushButton::click);
        gate_->addShortcut(sc, tr(k.what));
    }
    for (int i = 0; i < 3; ++i) {
        auto* key = new QShortcut(QKeySequence(Qt::Key_1 + i), this);
        connect(key, &QShortcut::activated, this, [this, i] { mode_->setCurrentIndex(i); });
        gate_->addShortcut(key, tr("Jog mode: %1").arg(mode_->itemText(i)));
    }
    gate_->addZone(this);
    connect(gate_, &JogKeyGate::liveChanged, this, &TeachBox::showLive);
    connect(everywhere_, &QPushButton::toggled, gate_, &JogKeyGate::setEverywhere);
    connect(gate_, &JogKeyGate::everywhereChanged, everywhere_, &QPushButton::setChecked);
    // A click on a button of the box brings the keys here (the buttons take no focus themselves,
    // so Space on them is the gripper's, never a second click).
    for (QPushButton* b : findChildren<QPushButton*>())
        if (b != everywhere_)
            connect(b, &QPushButton::pressed, this, [this] { setFocus(Qt::MouseFocusReason); });
    // A choice in the mode or step box hands the keys back to the box.
    for (QComboBox* c : {mode_, step_})
        connect(c, qOverload<int>(&QComboBox::activated), this,
                [this] { setFocus(Qt::OtherFocusReason); });

    connect(mode_, qOverload<int>(&QComboBox::currentIndexChanged), this, &TeachBox::relabelAxes);
    connect(speed_, qOverload<int>(&QSpinBox::valueChanged), session_, &StudioSession::setSpeed);
    connect(grip_, &QPushButton::clicked, session_, &StudioSession::toggleGripper);
    connect(here_, &QPushButton::clicked, this, [this] { session_->recordHere(); });
    connect(safe_, &QPushButton::clicked, this, [this] { session_->moveToSafe(); });
    connect(setSafe_, &QPushButton::clicked, session_, &StudioSession::setSafeHere);
    connect(session_, &StudioSession::robotMoved, this, &TeachBox::refresh);
    connect(session_, &StudioSession::gripperStateChanged, this, &TeachBox::refresh);
    connect(session_, &StudioSession::refused, refusal_, &QLabel::setText);
    relabelAxes();
    refresh();
    showLive(gate_->isLive());
}

double TeachBox::stepSize() const { return step_->currentData().toDouble(); }

void TeachBox::jog(int axis, int sign) {
    refusal_->clear();
    session_->jog(static_cast<JogMode>(mode_->currentIndex()), axis, sign * stepSize());
}

void TeachBox::showLive(bool live) {
    indicator_->setProperty("live", live);
    if (live) {
        indicator_->setText(tr("JOG KEYS LIVE"));
        indicator_->setStyleSheet(
            "background: #ffb300; color: black; font-weight: bold; padding: 2px 4px;");
    } else {
        indicator_->setText(tr("Jog keys off"));
        indicator_->setStyleSheet("color: #606060; padding: 2px 4px;");
    }
}

void TeachBox::relabelAxes() {
    const bool j = mode_->currentIndex() == static_cast<int>(JogMode::Joint);
    for (int a = 0; a < 4; ++a) {
        jog_[a][0]->setText(QStringLiteral("%1 -").arg(j ? kAxisJoint[a] : kAxisWorld[a]));
        jog_[a][1]->setText(QStringLiteral("%1 +").arg(j ? kAxisJoint[a] : kAxisWorld[a]));
    }
}

void TeachBox::refresh() {
    const auto q = session_->joints();
    QString html = QStringLiteral("<table cellspacing=0>");
    static const char* unit[4] = {"deg", "deg", "mm", "deg"};
    for (int i = 0; i < 4; ++i)
        html +=
            QStringLiteral("<tr><td>J%1&nbsp;</td><td align=right>%2 %3</td><td>&nbsp;%4</td></tr>")
                .arg(i + 1)
                .arg(q[i], 0, 'f', 2)
                .arg(unit[i])
                .arg(session_->jointLimitsText(i).toHtmlEscaped());
    html += QStringLiteral("</table>");
    joints_->setText(html);
    // Three rows (x with yaw, y with pitch, z with roll) so that the dock need not be as wide as
    // all six.
    const LocationTuple t = session_->here().decompose();
    const double v[6] = {t.x, t.yaw, t.y, t.pitch, t.z, t.roll};
    static const char* name[6] = {"x", "yaw", "y", "pitch", "z", "roll"};
    QString loc = QStringLiteral("<b>HERE</b><table cellspacing=0><tr>");
    for (int i = 0; i < 6; ++i) {
        if (i == 2 || i == 4) loc += QStringLiteral("</tr><tr>");
        loc += QStringLiteral("<td>%1&nbsp;</td><td align=right>%2&nbsp;&nbsp;</td>")
                   .arg(name[i])
                   .arg(v[i], 0, 'f', 2);
    }
    location_->setText(loc + QStringLiteral("</tr></table>"));
    grip_->setText(session_->gripperClosed() ? tr("OPEN") : tr("CLOSE"));
}

}  // namespace visguide::ui

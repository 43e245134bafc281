#include "widgets/GripperPanel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "StudioSession.h"

namespace visguide::ui {

namespace {
QDoubleSpinBox* mmBox(const char* name, double lo, double hi) {
    auto* b = new QDoubleSpinBox;
    b->setObjectName(name);
    b->setRange(lo, hi);
    b->setDecimals(2);
    b->setSingleStep(0.5);
    b->setKeyboardTracking(false);
    return b;
}
}  // namespace

GripperPanel::GripperPanel(StudioSession* session, QWidget* parent)
    : QWidget(parent), session_(session) {
    // One compact grid, two label/field pairs a row and no group frames, so that the panel, the
    // teach flow above it and the camera view all fit a 1024x700 window.
    auto* layout = new QVBoxLayout(this);
    auto* grid = new QGridLayout;
    grid->setVerticalSpacing(3);
    layout->addLayout(grid);
    // Only what the engine supports: the clear-grip test and the robot model know a parallel
    // two-finger gripper today.
    fingers_ = new QComboBox;
    fingers_->setObjectName("fingerCount");
    fingers_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    fingers_->setMinimumContentsLength(3);
    for (int n : StudioSession::supportedFingerCounts()) fingers_->addItem(QString::number(n), n);
    fingers_->setToolTip(
        tr("Number of fingers: a parallel two-finger gripper (the clear-grip test and the robot "
           "model support no other yet)"));
    width_ = mmBox("fingerWidth", 0.5, 50);
    width_->setToolTip(tr("Finger width in mm, along the closing direction (tool y)"));
    height_ = mmBox("fingerHeight", 0.5, 80);
    height_->setToolTip(tr("Finger height in mm, across the closing direction (tool x)"));
    opening_ = mmBox("opening", 0, 120);
    opening_->setToolTip(tr("Opening between the fingers at the grasp, mm"));
    margin_ = mmBox("safetyMargin", 0, 20);
    margin_->setToolTip(
        tr("Safety margin in mm around each finger that must be belt too (at least half a pixel "
           "where sub-pixel overlaps matter)"));
    int row = 0;
    const std::pair<QString, QWidget*> fields[] = {{tr("Fingers"), fingers_},
                                                   {tr("Opening"), opening_},
                                                   {tr("Width"), width_},
                                                   {tr("Height"), height_},
                                                   {tr("Margin"), margin_}};
    for (int i = 0; i < 5; ++i) {
        grid->addWidget(new QLabel(fields[i].first), row + i / 2, (i % 2) * 2);
        grid->addWidget(fields[i].second, row + i / 2, (i % 2) * 2 + 1);
    }
    row += 3;
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(3, 1);

    indicator_ = new QLabel;
    indicator_->setObjectName("clearIndicator");
    indicator_->setAlignment(Qt::AlignCenter);
    indicator_->setMinimumHeight(22);
    indicator_->setToolTip(
        tr("The clear-grip test at the tool: green when every finger window at the tool's location "
           "covers only "
           "belt (section 5's clear-grip test)"));
    fingersText_ = new QLabel;
    fingersText_->setObjectName("fingerFractions");
    fingersText_->setWordWrap(true);
    fingersText_->setToolTip(
        tr("Per finger, numbered from 1: the share of belt (background) under its window and its "
           "clearance to the nearest part, in mm (negative: over a part)"));
    grid->addWidget(indicator_, row++, 0, 1, 4);
    grid->addWidget(fingersText_, row++, 0, 1, 4);

    auto* gsGrid = new QGridLayout;
    gsGrid->setVerticalSpacing(2);
    layout->addLayout(gsGrid);
    static const char* names[4] = {"x_off", "y_off", "rz_off", "z_off"};
    static const char* units[4] = {"mm", "mm", "deg", "mm"};
    for (int i = 0; i < 4; ++i) {
        gs_[i] = new QLabel("-");
        gs_[i]->setObjectName(QStringLiteral("gs_%1").arg(names[i]));
        gs_[i]->setProperty("unit", units[i]);
        gs_[i]->setToolTip(
            tr("The grasping style Gs_m the tool's location implies, shown while "
               "the clear-grip test is ok"));
        gsGrid->addWidget(new QLabel(QStringLiteral("%1 [%2]").arg(names[i], units[i])), i / 2,
                          (i % 2) * 2);
        gsGrid->addWidget(gs_[i], i / 2, (i % 2) * 2 + 1);
    }
    gsGrid->setColumnStretch(1, 1);
    gsGrid->setColumnStretch(3, 1);

    auto* cf = new QHBoxLayout;
    class_ = new QComboBox;
    class_->setObjectName("className");
    class_->setEditable(true);
    class_->setInsertPolicy(QComboBox::NoInsert);
    // As wide as the dock allows, not as wide as the longest class name.
    class_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    class_->setMinimumContentsLength(5);
    class_->setToolTip(tr("The class the grip is taught for: an existing one, or a new name"));
    teach_ = new QPushButton(tr("Teach grip"));
    teach_->setObjectName("teachGripButton");
    teach_->setToolTip(
        tr("Steps 5-13: OPENI, DEPARTS 100, MOVE safe, VLOCATE, compute Gs_m, "
           "store the grip (Ctrl+T)"));
    cf->addWidget(new QLabel(tr("Class")));
    cf->addWidget(class_, 1);
    cf->addWidget(teach_);
    layout->addLayout(cf);
    teachHint_ = new QLabel;
    teachHint_->setObjectName("teachHint");
    teachHint_->setWordWrap(true);
    teachHint_->setToolTip(tr("What is still to do before Teach grip can run"));
    teachHint_->setStyleSheet("color: #805000;");
    layout->addWidget(teachHint_);
    layout->addStretch();

    for (auto* b : {width_, height_, opening_, margin_})
        connect(b, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
                &GripperPanel::pushSettings);
    connect(fingers_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            &GripperPanel::pushSettings);
    connect(class_->lineEdit(), &QLineEdit::editingFinished, this,
            [this] { session_->setCurrentClass(class_->currentText().trimmed()); });
    connect(class_, qOverload<int>(&QComboBox::activated), this,
            [this](int) { session_->setCurrentClass(class_->currentText().trimmed()); });
    connect(teach_, &QPushButton::clicked, this, [this] {
        session_->setCurrentClass(class_->currentText().trimmed());
        session_->teachGrip();
    });
    connect(session_, &StudioSession::gripperSettingsChanged, this, &GripperPanel::pullSettings);
    connect(session_, &StudioSession::teachStepChanged, this, &GripperPanel::refreshTeachButton);
    connect(session_, &StudioSession::gripperStateChanged, this, &GripperPanel::refreshTeachButton);
    connect(session_, &StudioSession::currentClassChanged, this, &GripperPanel::refreshTeachButton);
    connect(session_, &StudioSession::clearGripChanged, this, &GripperPanel::refreshClearGrip);
    connect(session_, &StudioSession::currentClassChanged, this, [this](const QString& n) {
        if (class_->currentText() != n) class_->setEditText(n);
    });
    connect(session_, &StudioSession::libraryChanged, this, [this] {
        const QString cur = class_->currentText();
        class_->clear();
        QStringList names = session_->partClassNames();
        for (const auto& c : session_->classes())
            if (!names.contains(c.name)) names << c.name;
        class_->addItems(names);
        class_->setEditText(cur);
    });
    emit session_->libraryChanged();
    class_->setEditText(session_->currentClass());
    pullSettings();
    refreshClearGrip();
}

void GripperPanel::pushSettings() {
    if (pulling_) return;
    GripperSettings s;
    s.fingers = fingers_->currentData().toInt();
    s.finger_width_mm = width_->value();
    s.finger_height_mm = height_->value();
    s.opening_mm = opening_->value();
    s.safety_margin_mm = margin_->value();
    if (s != session_->gripper()) session_->changeGripper(s);
}

void GripperPanel::pullSettings() {
    pulling_ = true;
    const GripperSettings s = session_->gripper();
    fingers_->setCurrentIndex(fingers_->findData(s.fingers));
    width_->setValue(s.finger_width_mm);
    height_->setValue(s.finger_height_mm);
    opening_->setValue(s.opening_mm);
    margin_->setValue(s.safety_margin_mm);
    pulling_ = false;
}

void GripperPanel::refreshClearGrip() {
    const ClearGripState st = session_->clearGrip();
    if (st.clear) {
        indicator_->setText(tr("CLEAR"));
        indicator_->setStyleSheet("background: #1f9d3a; color: white; font-weight: bold;");
    } else {
        indicator_->setText(tr("NOT CLEAR"));
        indicator_->setStyleSheet("background: #c62828; color: white; font-weight: bold;");
    }
    indicator_->setProperty("clear", st.clear);
    QStringList lines;
    for (int i = 0; i < st.fingers.size(); ++i) {
        const auto& f = st.fingers[i];
        lines << tr("finger %1: background %2 %, clearance %3 mm%4")
                     .arg(i + 1)
                     .arg(f.background * 100.0, 0, 'f', 1)
                     .arg(f.clearance_mm, 0, 'f', 2)
                     .arg(f.visible ? QString() : tr(" (outside the view)"));
    }
    if (!st.reason.isEmpty()) lines << st.reason;
    fingersText_->setText(lines.join('\n'));
    if (st.gs) {
        const double v[4] = {st.gs->x_off, st.gs->y_off, st.gs->rz_off, st.gs->z_off};
        for (int i = 0; i < 4; ++i) gs_[i]->setText(QString::number(v[i], 'f', 2));
    } else {
        for (auto* l : gs_) l->setText("-");
    }
    refreshTeachButton();
}

void GripperPanel::refreshTeachButton() {
    // Enabled once CLOSEI/OPENI/CLOSEI and HERE are done and the test is ok; else one line why.
    const QString why = session_->teachBlocker();
    teach_->setEnabled(why.isEmpty());
    teachHint_->setText(why);
}

}  // namespace visguide::ui

#include "widgets/ConveyorPage.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>

#include "ConveyorRunJob.h"
#include "StudioSettings.h"
#include "models/ConveyorCounterModel.h"
#include "widgets/CameraView.h"

namespace visguide::ui {

namespace {
QString kRunFormat() { return ConveyorPage::tr("%p% of the parts past the robot"); }
}  // namespace

ConveyorPage::ConveyorPage(QWidget* parent)
    : QWidget(parent), job_(new ConveyorRunJob(this)), model_(new ConveyorCounterModel(this)) {
    auto* layout = new QHBoxLayout(this);
    // Settings | the camera | the counters: the page lives in a wide, low dock.
    auto* sidePanel = new QWidget;
    sidePanel->setMaximumWidth(380);  // the camera gets the rest
    auto* side = new QVBoxLayout(sidePanel);
    side->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(sidePanel);

    auto* form = new QFormLayout;
    parts_ = new QSpinBox;
    parts_->setObjectName("conveyorParts");
    parts_->setRange(1, 1000000);
    parts_->setValue(40);
    seed_ = new QSpinBox;
    seed_->setObjectName("conveyorSeed");
    seed_->setRange(0, 1000000000);
    seed_->setValue(1);
    // From 0 so that a stopped belt can be typed, and refused with a message.
    belt_ = new QDoubleSpinBox;
    belt_->setObjectName("conveyorBeltSpeed");
    belt_->setRange(0, 2000);
    belt_->setDecimals(1);
    belt_->setSingleStep(10);
    belt_->setSuffix(tr(" mm/s"));
    belt_->setValue(100);
    touching_ = new QDoubleSpinBox;
    touching_->setObjectName("conveyorTouching");
    touching_->setRange(0, 1);
    touching_->setDecimals(2);
    touching_->setSingleStep(0.05);
    touching_->setValue(0.2);
    touching_->setToolTip(tr("Share of the parts placed touching or close to a neighbour"));
    clearGrip_ = new QCheckBox(tr("Clear-grip test"));
    clearGrip_->setObjectName("conveyorClearGrip");
    clearGrip_->setChecked(true);
    clearGrip_->setToolTip(
        tr("Off: every part is grasped with grip 1, unchecked (the paper's run without FGP_m)"));
    servo_ = new QComboBox;
    servo_->setObjectName("conveyorServo");
    servo_->addItem(tr("EOL (endpoint open-loop)"), int(ServoStructure::EndpointOpenLoop));
    servo_->addItem(tr("ECL (endpoint closed-loop)"), int(ServoStructure::EndpointClosedLoop));
    calibError_ = new QDoubleSpinBox;
    calibError_->setObjectName("conveyorCalibError");
    calibError_->setRange(0, 50);
    calibError_->setDecimals(1);
    calibError_->setSuffix(tr(" mm"));
    calibError_->setToolTip(
        tr("to.cam off by this much at run time, as if the camera had been knocked"));
    pace_ = new QComboBox;
    pace_->setObjectName("conveyorPace");
    pace_->addItem(tr("Real time"), 1.0);
    pace_->addItem(tr("10\u00d7 real time"), 10.0);
    pace_->addItem(tr("Fast (as fast as it runs)"), 0.0);
    pace_->setCurrentIndex(2);
    form->addRow(tr("Parts"), parts_);
    form->addRow(tr("Seed"), seed_);
    form->addRow(tr("Belt speed"), belt_);
    form->addRow(tr("Touching share"), touching_);
    form->addRow(QString(), clearGrip_);
    form->addRow(tr("Servo"), servo_);
    form->addRow(tr("Calibration error"), calibError_);
    form->addRow(tr("Play"), pace_);
    side->addLayout(form);

    auto* buttons = new QHBoxLayout;
    start_ = new QPushButton(tr("Start"));
    start_->setObjectName("conveyorStart");
    cancel_ = new QPushButton(tr("Cancel"));
    cancel_->setObjectName("conveyorCancel");
    cancel_->setEnabled(false);
    buttons->addWidget(start_);
    buttons->addWidget(cancel_);
    side->addLayout(buttons);
    bar_ = new QProgressBar;
    bar_->setObjectName("conveyorProgress");
    bar_->setRange(0, 1000);
    bar_->setValue(0);
    bar_->setFormat(kRunFormat());
    side->addWidget(bar_);
    message_ = new QLabel(
        tr("The sample cell's COIN, TE and LIG on the belt, as `visguide run` runs them."));
    message_->setObjectName("conveyorMessage");
    message_->setWordWrap(true);
    side->addWidget(message_);

    table_ = new QTableView;
    table_->setObjectName("conveyorCounters");
    table_->setModel(model_);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->horizontalHeader()->setSectionResizeMode(ConveyorCounterModel::Name,
                                                     QHeaderView::ResizeToContents);
    table_->verticalHeader()->hide();
    table_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->setSelectionMode(QAbstractItemView::NoSelection);
    table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    table_->setMinimumWidth(330);
    grasp_ = new QLabel;
    grasp_->setObjectName("conveyorLastGrasp");
    grasp_->setWordWrap(true);
    side->addWidget(grasp_);
    side->addStretch(1);

    view_ = new CameraView;
    view_->setObjectName("conveyorCameraView");
    layout->addWidget(view_, 1);
    layout->addWidget(table_);

    // The settings last used (QSettings), and each change remembered at once.
    QVector<double> paces;
    for (int i = 0; i < pace_->count(); ++i) paces << pace_->itemData(i).toDouble();
    showRequest(StudioSettings::conveyorRequest(QSettings(), paces));
    auto remember = [this] {
        QSettings settings;
        StudioSettings::setConveyorRequest(settings, request());
    };
    for (QSpinBox* b : {parts_, seed_})
        connect(b, qOverload<int>(&QSpinBox::valueChanged), this, remember);
    for (QDoubleSpinBox* b : {belt_, touching_, calibError_})
        connect(b, qOverload<double>(&QDoubleSpinBox::valueChanged), this, remember);
    connect(clearGrip_, &QCheckBox::toggled, this, remember);
    for (QComboBox* b : {servo_, pace_})
        connect(b, qOverload<int>(&QComboBox::currentIndexChanged), this, remember);

    connect(start_, &QPushButton::clicked, this, [this] {
        started_ = false;
        job_->start(request());
    });
    connect(cancel_, &QPushButton::clicked, job_, &ConveyorRunJob::cancel);
    connect(job_, &ConveyorRunJob::started, this, [this] {
        started_ = true;
        frames_ = 0;
        model_->clear();
        start_->setEnabled(false);
        cancel_->setEnabled(true);
        bar_->setFormat(kRunFormat());
        bar_->setRange(0, 1000);
        bar_->setValue(0);
        grasp_->clear();
        message_->setText(tr("Starting..."));
    });
    // The set-up shows from the start: a busy bar while the sample cell is built (first run
    // only), then the parts laid out on the belt; the run's share once the belt moves.
    connect(job_, &ConveyorRunJob::setupProgress, this, [this](int done, int total) {
        if (!job_->isRunning()) return;  // a late report of a run already over
        bar_->setRange(0, total);
        bar_->setValue(done);
        if (total == 0) {
            bar_->setFormat(tr("Building the sample cell (first run only)"));
            message_->setText(
                tr("Building the sample cell: its classes are trained and taught "
                   "once, the first run only (Cancel stops waiting)."));
        } else {
            bar_->setFormat(tr("Laying out the belt: %v of %m parts"));
            message_->setText(tr("Laying out %1 parts on the belt...").arg(total));
        }
    });
    connect(job_, &ConveyorRunJob::progress, this, [this](int done, int total) {
        bar_->setFormat(kRunFormat());
        bar_->setRange(0, total);
        bar_->setValue(done);
    });
    connect(job_, &ConveyorRunJob::frameReady, this, &ConveyorPage::showFrame);
    connect(job_, &ConveyorRunJob::graspMade, this, &ConveyorPage::showGrasp);
    connect(job_, &ConveyorRunJob::tallyChanged, this,
            [this](const CellTally& t, double) { model_->setTally(t); });
    connect(job_, &ConveyorRunJob::finished, this, &ConveyorPage::showFinished);
}

ConveyorRunRequest ConveyorPage::request() const {
    ConveyorRunRequest r;
    r.parts = parts_->value();
    r.seed = unsigned(seed_->value());
    r.belt_speed_mm_s = belt_->value();
    r.touching_share = touching_->value();
    r.clear_grip_test = clearGrip_->isChecked();
    r.servo = ServoStructure(servo_->currentData().toInt());
    r.calib_error_mm = calibError_->value();
    r.pace = pace_->currentData().toDouble();
    r.cell = cell_;
    return r;
}

void ConveyorPage::showRequest(const ConveyorRunRequest& r) {
    parts_->setValue(r.parts);
    seed_->setValue(int(r.seed));
    belt_->setValue(r.belt_speed_mm_s);
    touching_->setValue(r.touching_share);
    clearGrip_->setChecked(r.clear_grip_test);
    servo_->setCurrentIndex(std::max(0, servo_->findData(int(r.servo))));
    calibError_->setValue(r.calib_error_mm);
    pace_->setCurrentIndex(std::max(0, pace_->findData(r.pace)));
}

void ConveyorPage::showFrame(const ConveyorFrame& frame) {
    view_->setImage(frame.image);
    view_->setOverlay(frame.overlay);
    ++frames_;
    message_->setText(tr("Belt time %1 s: %2 instances in view, %3 with a clear grip, %4 with "
                         "none. %5 frames shown.")
                          .arg(frame.t_s, 0, 'f', 1)
                          .arg(frame.instances)
                          .arg(frame.with_grip)
                          .arg(frame.no_clear_grip)
                          .arg(frames_));
}

void ConveyorPage::showGrasp(const ConveyorGrasp& g) {
    grasp_->setText(tr("Last grasp at %1 s: part %2 (%3, grip %4): %5, %6 mm off.")
                        .arg(g.t_s, 0, 'f', 1)
                        .arg(g.part_id)
                        .arg(g.class_name)
                        .arg(g.grip_number)
                        .arg(QString(g.outcome).replace('_', ' '))
                        .arg(g.grasp_error_mm, 0, 'f', 2));
}

void ConveyorPage::showEvent(QShowEvent* e) {
    QWidget::showEvent(e);
    // The first run should start at once: the sample cell is built while the operator chooses
    // the settings.
    ConveyorRunJob::prepareCell(cell_);
}

void ConveyorPage::showFinished(bool ok) {
    if (bar_->maximum() == 0) bar_->setRange(0, 1000);  // no busy bar left behind
    bar_->setFormat(kRunFormat());
    start_->setEnabled(true);
    cancel_->setEnabled(false);
    const ConveyorOutcome& o = job_->outcome();
    if (ok) {
        model_->setReport(o.report);
        bar_->setValue(bar_->maximum());
        message_->setText(
            tr("Done: %1 parts, %2 picked, %3 collisions, %4 skipped for no clear grip, %5 missed; "
               "%6 picks/min, %7x faster than the belt. %8 frames shown of %9 images.")
                .arg(o.report.parts)
                .arg(o.report.picked)
                .arg(o.report.collisions)
                .arg(o.report.skipped_no_clear_grip)
                .arg(o.report.missed)
                .arg(o.report.picks_per_min, 0, 'f', 1)
                .arg(o.report.sim_speedup, 0, 'f', 1)
                .arg(frames_)
                .arg(o.report.images));
    } else if (o.cancelled) {
        model_->setTally(o.tally);
        message_->setText(
            tr("Cancelled (%1): the counters are those of the run so far.").arg(o.error));
    } else if (!started_) {
        message_->setText(tr("Refused: %1").arg(o.error));
    } else {
        message_->setText(tr("Run failed: %1").arg(o.error));
    }
}

}  // namespace visguide::ui

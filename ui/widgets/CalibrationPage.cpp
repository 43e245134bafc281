#include "widgets/CalibrationPage.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "CalibrationJob.h"
#include "StudioSession.h"

namespace visguide::ui {

CalibrationPage::CalibrationPage(StudioSession* session, QWidget* parent)
    : QWidget(parent), session_(session), job_(new CalibrationJob(session, this)) {
    auto* layout = new QVBoxLayout(this);
    auto* intro = new QLabel(
        tr("The robot carries a round target from the camera centre: three bootstrap moves, "
           "then a grid of points over the field of view; at each point the target's centre "
           "in pixels and the robot's encoder location make one pair, and the pairs give "
           "to.cam[cam] (the robot as a measuring device)."));
    intro->setWordWrap(true);
    layout->addWidget(intro);
    current_ = new QLabel;
    current_->setObjectName("currentCalibration");
    current_->setWordWrap(true);
    layout->addWidget(current_);

    auto* row = new QHBoxLayout;
    run_ = new QPushButton(tr("Run calibration"));
    run_->setObjectName("runCalibrationButton");
    cancel_ = new QPushButton(tr("Cancel"));
    cancel_->setObjectName("cancelCalibrationButton");
    cancel_->setEnabled(false);
    accept_ = new QPushButton(tr("Accept"));
    accept_->setObjectName("acceptCalibrationButton");
    accept_->setEnabled(false);
    row->addWidget(run_);
    row->addWidget(cancel_);
    row->addStretch();
    layout->addLayout(row);
    row = new QHBoxLayout;  // a second row, so that the page fits a narrow dock
    row->addWidget(accept_);
    row->addStretch();
    layout->addLayout(row);

    bar_ = new QProgressBar;
    bar_->setObjectName("calibrationProgress");
    bar_->setValue(0);
    layout->addWidget(bar_);

    table_ = new QTableWidget(0, 5);
    table_->setObjectName("residualTable");
    table_->setHorizontalHeaderLabels(
        {tr("u [px]"), tr("v [px]"), tr("x [mm]"), tr("y [mm]"), tr("residual [mm]")});
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    layout->addWidget(table_, 1);
    summary_ = new QLabel;
    summary_->setObjectName("calibrationSummary");
    summary_->setWordWrap(true);
    layout->addWidget(summary_);

    auto showCurrent = [this] {
        const Calibration& c = session_->calibration();
        current_->setText(tr("In use: %1 mm/px, RMS %2 mm, to.cam = %3")
                              .arg(c.mmPerPixel(), 0, 'f', 4)
                              .arg(c.rms_mm, 0, 'f', 3)
                              .arg(QString::fromStdString(c.X_base_vis().toString(2))));
    };
    showCurrent();
    connect(session_, &StudioSession::calibrationChanged, this, showCurrent);

    connect(run_, &QPushButton::clicked, this, [this] { job_->start(); });
    connect(cancel_, &QPushButton::clicked, job_, &CalibrationJob::cancel);
    connect(accept_, &QPushButton::clicked, this, [this] {
        session_->setCalibration(job_->outcome().calibration);
        accept_->setEnabled(false);
        summary_->setText(summary_->text() + tr(" Accepted."));
    });
    connect(job_, &CalibrationJob::started, this, [this] {
        run_->setEnabled(false);
        cancel_->setEnabled(true);
        accept_->setEnabled(false);
        table_->setRowCount(0);
        bar_->setValue(0);
        summary_->setText(tr("Calibrating..."));
    });
    connect(job_, &CalibrationJob::progress, this, [this](int done, int total) {
        bar_->setMaximum(total);
        bar_->setValue(done);
    });
    connect(job_, &CalibrationJob::finished, this, &CalibrationPage::showOutcome);
}

void CalibrationPage::showOutcome(bool ok) {
    run_->setEnabled(true);
    run_->setText(tr("Redo calibration"));
    cancel_->setEnabled(false);
    const CalibrationOutcome& o = job_->outcome();
    if (!ok) {
        summary_->setText(o.cancelled ? tr("Cancelled; the calibration in use is unchanged.")
                                      : tr("Calibration failed: %1").arg(o.error));
        return;
    }
    table_->setRowCount(int(o.pairs.size()));
    double worst = 0;
    for (int i = 0; i < int(o.pairs.size()); ++i) {
        const auto& p = o.pairs[size_t(i)];
        const double r = o.calibration.residuals_mm.at(size_t(i));
        worst = std::max(worst, r);
        const double vals[5] = {p.uv.x(), p.uv.y(), p.xy.x(), p.xy.y(), r};
        for (int c = 0; c < 5; ++c)
            table_->setItem(i, c,
                            new QTableWidgetItem(QString::number(vals[c], 'f', c == 4 ? 3 : 2)));
    }
    bar_->setValue(bar_->maximum());
    summary_->setText(tr("%1 points, RMS %2 mm, worst %3 mm, %4 mm/px.")
                          .arg(o.pairs.size())
                          .arg(o.calibration.rms_mm, 0, 'f', 3)
                          .arg(worst, 0, 'f', 3)
                          .arg(o.calibration.mmPerPixel(), 0, 'f', 4));
    accept_->setEnabled(true);
}

}  // namespace visguide::ui

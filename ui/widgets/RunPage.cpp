#include "widgets/RunPage.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include "BatchRunJob.h"
#include "StudioSession.h"

namespace visguide::ui {

RunPage::RunPage(StudioSession* session, QWidget* parent)
    : QWidget(parent), session_(session), batch_(new BatchRunJob(session, this)) {
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    count_ = new QSpinBox;
    count_->setObjectName("partCount");
    count_->setRange(1, 20);
    count_->setValue(6);
    touching_ = new QSpinBox;
    touching_->setObjectName("touchingPairs");
    touching_->setRange(0, 5);
    touching_->setValue(2);
    seed_ = new QSpinBox;
    seed_->setObjectName("sceneSeed");
    seed_->setRange(0, 1000000);
    seed_->setValue(1);
    form->addRow(tr("Parts"), count_);
    form->addRow(tr("Touching pairs"), touching_);
    form->addRow(tr("Seed"), seed_);
    layout->addLayout(form);

    auto* row = new QHBoxLayout;
    scene_ = new QPushButton(tr("Random scene"));
    scene_->setToolTip(tr("A new random scene of the taught classes, some parts touching"));
    scene_->setObjectName("randomSceneButton");
    locate_ = new QPushButton(tr("Locate"));
    locate_->setToolTip(
        tr("Locate every instance and run the clear-grip test on its grips (Ctrl+L)"));
    locate_->setObjectName("locateButton");
    locate_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
    row->addWidget(scene_);
    row->addWidget(locate_);
    row->addStretch();
    layout->addLayout(row);

    table_ = new QTableWidget(0, 7);
    table_->setObjectName("runTable");
    table_->setHorizontalHeaderLabels({tr("class"), tr("score"), tr("x [mm]"), tr("y [mm]"),
                                       tr("rz [deg]"), tr("grip"), tr("pick / why not")});
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    layout->addWidget(table_, 1);
    summary_ = new QLabel;
    summary_->setObjectName("runSummary");
    summary_->setWordWrap(true);
    layout->addWidget(summary_);

    auto* batchRow = new QHBoxLayout;
    scenes_ = new QSpinBox;
    scenes_->setObjectName("batchScenes");
    scenes_->setRange(1, 1000);
    scenes_->setValue(20);
    scenes_->setSuffix(tr(" scenes"));
    batchRun_ = new QPushButton(tr("Batch run"));
    batchRun_->setObjectName("batchRunButton");
    batchCancel_ = new QPushButton(tr("Cancel"));
    batchCancel_->setObjectName("batchCancelButton");
    batchCancel_->setEnabled(false);
    batchBar_ = new QProgressBar;
    batchBar_->setObjectName("batchProgress");
    batchBar_->setValue(0);
    // Two rows, so that the page fits a dock a third of a 1024 px window wide.
    batchRow->addWidget(scenes_);
    batchRow->addWidget(batchRun_);
    layout->addLayout(batchRow);
    batchRow = new QHBoxLayout;
    batchRow->addWidget(batchBar_, 1);
    batchRow->addWidget(batchCancel_);
    layout->addLayout(batchRow);
    batchText_ =
        new QLabel(tr("Batch: random scenes of the form above, located one after the other."));
    batchText_->setObjectName("batchCounters");
    batchText_->setWordWrap(true);
    layout->addWidget(batchText_);
    conveyorOpen_ = new QPushButton(tr("Conveyor: play a run live..."));
    conveyorOpen_->setObjectName("conveyorOpenButton");
    conveyorOpen_->setToolTip(
        tr("Parts arriving on the belt, picked on the fly (visguide run), shown frame by frame"));
    layout->addWidget(conveyorOpen_);
    connect(conveyorOpen_, &QPushButton::clicked, this, &RunPage::conveyorRequested);

    connect(batchRun_, &QPushButton::clicked, this, [this] {
        BatchRequest r;
        r.scenes = scenes_->value();
        r.parts_per_scene = count_->value();
        r.touching_pairs = touching_->value();
        r.seed = unsigned(seed_->value());
        batch_->start(r);
    });
    connect(batchCancel_, &QPushButton::clicked, batch_, &BatchRunJob::cancel);
    connect(batch_, &BatchRunJob::started, this, [this] {
        batchRun_->setEnabled(false);
        batchCancel_->setEnabled(true);
        batchBar_->setMaximum(scenes_->value());
        batchBar_->setValue(0);
        batchText_->setText(tr("Batch running..."));
    });
    connect(batch_, &BatchRunJob::progress, this, [this](int done, int total) {
        batchBar_->setMaximum(total);
        batchBar_->setValue(done);
        showBatch(false);
    });
    connect(batch_, &BatchRunJob::finished, this, [this] { showBatch(true); });

    connect(scene_, &QPushButton::clicked, this, [this] {
        session_->randomScene(count_->value(), unsigned(seed_->value()), touching_->value());
        seed_->setValue(seed_->value() + 1);
        table_->setRowCount(0);
        summary_->setText(
            tr("New scene: %1 parts. Press Locate.").arg(session_->scene().parts.size()));
    });
    connect(locate_, &QPushButton::clicked, this, [this] { session_->locateAll(); });
    connect(session_, &StudioSession::runFinished, this, &RunPage::showRun);
}

void RunPage::showRun() {
    const auto run = session_->lastRun();
    table_->setRowCount(run.size());
    int picked = 0;
    for (int i = 0; i < run.size(); ++i) {
        const RunInstance& r = run[i];
        const LocationTuple t = r.X_base_obj.decompose();
        QStringList tried;
        for (const RunGripTry& t : r.tried)
            tried << tr("grip %1 turn %2: %3")
                         .arg(t.number)
                         .arg(t.turn)
                         .arg(t.reason.isEmpty() ? tr("clear and reachable") : t.reason);
        QStringList cells = {r.model,
                             QString::number(r.score, 'f', 2),
                             QString::number(t.x, 'f', 1),
                             QString::number(t.y, 'f', 1),
                             QString::number(r.X_base_obj.headingDeg(), 'f', 1),
                             r.grip > 0 ? QString::number(r.grip) : tr("none"),
                             r.pick ? QString::fromStdString(r.pick->toString(1)) : r.why};
        for (int c = 0; c < cells.size(); ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            if (c == 5) item->setForeground(r.grip > 0 ? QColor(20, 130, 40) : QColor(190, 20, 20));
            if (c == 6) item->setToolTip(tried.join('\n'));
            table_->setItem(i, c, item);
        }
        if (r.grip > 0) ++picked;
    }
    summary_->setText(tr("%1 instances located, %2 with a clear grip, %3 left on the table.")
                          .arg(run.size())
                          .arg(picked)
                          .arg(run.size() - picked));
}

void RunPage::showBatch(bool finished) {
    const BatchCounters& c = batch_->counters();
    QString text = tr("%1 scenes: %2 parts, %3 located, %4 picked, %5 no clear grip, %6 clear but "
                      "unreachable; %7 ms per scene.")
                       .arg(c.scenes)
                       .arg(c.parts)
                       .arg(c.located)
                       .arg(c.picked)
                       .arg(c.no_clear_grip)
                       .arg(c.unreachable)
                       .arg(c.scenes ? c.ms / c.scenes : 0.0, 0, 'f', 0);
    if (finished) {
        batchRun_->setEnabled(true);
        batchCancel_->setEnabled(false);
        const BatchOutcome& o = batch_->outcome();
        if (o.cancelled)
            text = tr("Cancelled (%1). ").arg(o.error) + text;
        else if (!o.ok)
            text = tr("Batch failed: %1").arg(o.error);
        else
            text = tr("Done. ") + text;
    }
    batchText_->setText(text);
}

}  // namespace visguide::ui

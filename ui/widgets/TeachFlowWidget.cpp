#include "widgets/TeachFlowWidget.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "StudioSession.h"

namespace visguide::ui {

TeachFlowWidget::TeachFlowWidget(StudioSession* session, QWidget* parent)
    : QWidget(parent), session_(session) {
    auto* layout = new QVBoxLayout(this);
    auto* row = new QHBoxLayout;
    shape_ = new QComboBox;
    shape_->setObjectName("placeShape");
    shape_->addItems(session_->partClassNames());
    place_ = new QPushButton(tr("Place part"));
    place_->setObjectName("placePartButton");
    clear_ = new QPushButton(tr("Clear table"));
    clear_->setObjectName("clearTableButton");
    row->addWidget(shape_, 1);
    row->addWidget(place_);
    row->addWidget(clear_);
    layout->addLayout(row);

    // What to do next comes first, so that a short dock cuts the list (which scrolls), not it.
    next_ = new QLabel;
    next_->setObjectName("nextHint");
    next_->setWordWrap(true);
    next_->setStyleSheet("background: #fff8d0; border: 1px solid #d8c060; padding: 6px;");
    layout->addWidget(next_);
    steps_ = new QListWidget;
    steps_->setObjectName("teachSteps");
    steps_->setSelectionMode(QAbstractItemView::NoSelection);
    for (int i = 0; i < teachStepCount(); ++i)
        steps_->addItem(teachStepTitle(static_cast<TeachStep>(i)));
    steps_->setWordWrap(true);
    steps_->setMinimumHeight(60);  // scrolls in a small window; the hint below stays in view
    layout->addWidget(steps_, 1);

    trace_ = new QPlainTextEdit;
    trace_->setObjectName("teachTrace");
    trace_->setReadOnly(true);
    trace_->setPlaceholderText(tr("The Fig. 4 trace of the last teaching appears here."));
    trace_->setMinimumHeight(40);
    layout->addWidget(trace_, 1);

    connect(place_, &QPushButton::clicked, this, [this] {
        session_->setCurrentClass(shape_->currentText());
        session_->placePartInView(shape_->currentText());
    });
    connect(clear_, &QPushButton::clicked, session_, &StudioSession::clearParts);
    connect(session_, &StudioSession::teachStepChanged, this, &TeachFlowWidget::refresh);
    connect(session_, &StudioSession::gripTaught, this, &TeachFlowWidget::refresh);
    refresh();
}

void TeachFlowWidget::refresh() {
    const int cur = static_cast<int>(session_->teachStep());
    for (int i = 0; i < steps_->count(); ++i) {
        auto* item = steps_->item(i);
        const bool done = i < cur || session_->teachStep() == TeachStep::Done;
        item->setText((done       ? QStringLiteral("\u2713 ")
                       : i == cur ? QStringLiteral("\u25B6 ")
                                  : QStringLiteral("   ")) +
                      teachStepTitle(static_cast<TeachStep>(i)));
        QFont f = item->font();
        f.setBold(i == cur);
        item->setFont(f);
        item->setForeground(done       ? QColor(30, 130, 50)
                            : i == cur ? QColor(0, 0, 0)
                                       : QColor(120, 120, 120));
    }
    next_->setText(tr("Next: %1").arg(teachStepHint(session_->teachStep())));
    trace_->setPlainText(session_->lastTeachTrace().join('\n'));
}

}  // namespace visguide::ui

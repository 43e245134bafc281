#pragma once
// RunPage: random scenes of the taught classes (touching parts included), locate them with the
// engine's PickPlanner, and see for every instance the grip chosen (the first clear and
// reachable one, CF) or why none is, with every grip tried in the tooltip. A batch of N scenes
// runs on a worker thread (BatchRunJob) with progress, counters and cancel. The conveyor run
// time, played live, has its own page (ConveyorPage): the button here asks for it.
#include <QWidget>

class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace visguide::ui {

class BatchRunJob;
class StudioSession;

class RunPage : public QWidget {
    Q_OBJECT
  public:
    explicit RunPage(StudioSession* session, QWidget* parent = nullptr);

    QPushButton* sceneButton() const { return scene_; }
    QPushButton* locateButton() const { return locate_; }
    QTableWidget* table() const { return table_; }
    QLabel* summaryLabel() const { return summary_; }
    BatchRunJob* batch() const { return batch_; }
    QSpinBox* batchScenes() const { return scenes_; }
    QPushButton* batchButton() const { return batchRun_; }
    QPushButton* batchCancelButton() const { return batchCancel_; }
    QProgressBar* batchProgress() const { return batchBar_; }
    QLabel* batchLabel() const { return batchText_; }
    QPushButton* conveyorButton() const { return conveyorOpen_; }

  signals:
    // The operator wants the conveyor page.
    void conveyorRequested();

  private:
    void showRun();
    void showBatch(bool finished);

    StudioSession* session_;
    QSpinBox* count_;
    QSpinBox* touching_;
    QSpinBox* seed_;
    QPushButton* scene_;
    QPushButton* locate_;
    QTableWidget* table_;
    QLabel* summary_;
    BatchRunJob* batch_;
    QSpinBox* scenes_;
    QPushButton* batchRun_;
    QPushButton* batchCancel_;
    QProgressBar* batchBar_;
    QLabel* batchText_;
    QPushButton* conveyorOpen_;
};

}  // namespace visguide::ui

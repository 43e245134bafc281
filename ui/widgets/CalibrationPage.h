#pragma once
// CalibrationPage: run the camera-robot calibration with a progress bar and cancel, see the
// residual of every point, then accept it (it becomes to.cam[cam]) or redo it.
#include <QWidget>

class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace visguide::ui {

class CalibrationJob;
class StudioSession;

class CalibrationPage : public QWidget {
    Q_OBJECT
  public:
    explicit CalibrationPage(StudioSession* session, QWidget* parent = nullptr);

    CalibrationJob* job() const { return job_; }
    QPushButton* runButton() const { return run_; }
    QPushButton* cancelButton() const { return cancel_; }
    QPushButton* acceptButton() const { return accept_; }
    QProgressBar* progressBar() const { return bar_; }
    QTableWidget* residualTable() const { return table_; }
    QLabel* summaryLabel() const { return summary_; }

  private:
    void showOutcome(bool ok);

    StudioSession* session_;
    CalibrationJob* job_;
    QPushButton* run_;
    QPushButton* cancel_;
    QPushButton* accept_;
    QProgressBar* bar_;
    QTableWidget* table_;
    QLabel* summary_;
    QLabel* current_;
};

}  // namespace visguide::ui

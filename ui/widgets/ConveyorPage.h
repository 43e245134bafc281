#pragma once
// ConveyorPage: the conveyor run time (issue 6) played live in the Studio. The run's settings
// as `visguide run` takes them (parts, seed, belt speed, touching share, clear-grip test, EOL or
// ECL servoing, calibration error) and how fast to play it (real time, 10x, as fast as
// possible); Start and Cancel; a camera view with every frame shown as it comes, the instances
// found and the grip chosen for each (its fingerprints) or a "no clear grip" cross; the live
// counters, then the full RunReport; a progress bar. The run is a ConveyorRunJob on a worker
// thread: this page only shows what it sends. The settings are remembered (StudioSettings).
#include <QWidget>
#include <memory>

#include "cellfile/CellDescription.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableView;

namespace visguide::ui {

class CameraView;
class ConveyorCounterModel;
class ConveyorRunJob;
struct ConveyorFrame;
struct ConveyorGrasp;
struct ConveyorRunRequest;

class ConveyorPage : public QWidget {
    Q_OBJECT
  public:
    explicit ConveyorPage(QWidget* parent = nullptr);

    // The request the settings describe now.
    ConveyorRunRequest request() const;
    // The cell the runs use (the Studio's); until set, the built-in sample cell.
    void setCell(std::shared_ptr<const CellDescription> cell) { cell_ = std::move(cell); }

    ConveyorRunJob* job() const { return job_; }
    ConveyorCounterModel* counters() const { return model_; }
    CameraView* cameraView() const { return view_; }
    QSpinBox* partsBox() const { return parts_; }
    QSpinBox* seedBox() const { return seed_; }
    QDoubleSpinBox* beltSpeedBox() const { return belt_; }
    QDoubleSpinBox* touchingBox() const { return touching_; }
    QCheckBox* clearGripBox() const { return clearGrip_; }
    QComboBox* servoBox() const { return servo_; }
    QDoubleSpinBox* calibErrorBox() const { return calibError_; }
    QComboBox* paceBox() const { return pace_; }
    QPushButton* startButton() const { return start_; }
    QPushButton* cancelButton() const { return cancel_; }
    QProgressBar* progressBar() const { return bar_; }
    QTableView* counterTable() const { return table_; }
    QLabel* messageLabel() const { return message_; }
    QLabel* graspLabel() const { return grasp_; }
    int framesShown() const { return frames_; }

  protected:
    void showEvent(QShowEvent* e) override;

  private:
    void showRequest(const ConveyorRunRequest& r);
    void showFrame(const ConveyorFrame& frame);
    void showGrasp(const ConveyorGrasp& grasp);
    void showFinished(bool ok);

    std::shared_ptr<const CellDescription> cell_;
    ConveyorRunJob* job_;
    ConveyorCounterModel* model_;
    CameraView* view_;
    QSpinBox* parts_;
    QSpinBox* seed_;
    QDoubleSpinBox* belt_;
    QDoubleSpinBox* touching_;
    QCheckBox* clearGrip_;
    QComboBox* servo_;
    QDoubleSpinBox* calibError_;
    QComboBox* pace_;
    QPushButton* start_;
    QPushButton* cancel_;
    QProgressBar* bar_;
    QTableView* table_;
    QLabel* message_;
    QLabel* grasp_;
    bool started_ = false;
    int frames_ = 0;
};

}  // namespace visguide::ui

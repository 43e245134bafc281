#pragma once
// ConveyorRunJob: one run of the conveyor picking cell (PickingCell on SampleCell's COIN, TE
// and LIG, the cell of `visguide run`) on a worker thread, played live. The cell's events are
// turned into Qt values on the worker (ConveyorFrameBuilder: a deep copy of the image, the
// overlay) and marshalled to the GUI thread in order (queued), with
//   - pacing by belt time (RunPacer): real time, k times faster, or as fast as it goes;
//   - at most FrameThrottle's rate of frames (20 per second, and no more than 2 waiting), so a
//     fast run never floods the GUI; the last frame of a run is always shown;
//   - the running tally at most as often, and always at the end.
// Cancel is prompt at any size, set-up included: the cell's heartbeat (every part laid out,
// every image, every robot decision), event and progress callbacks throw on the cancel flag (the
// cell has no cancel of its own), and so does the pacing wait.
// The cell (its classes trained and taught in code, a few seconds) is built on a thread of its
// own the first time (or when the page is first shown: prepareCell) and kept for the process; a
// run waits for it without blocking Cancel. setupProgress says where the set-up is.
#include <QString>
#include <memory>

#include "BackgroundJob.h"
#include "ConveyorFrame.h"
#include "ConveyorRunRequest.h"
#include "cell/RunReport.h"

namespace visguide::ui {

struct ConveyorOutcome {
    bool ok = false;
    bool cancelled = false;
    QString error;         // a refused setting, an engine error, or where the run was cancelled
    RunReport report;      // valid when ok
    CellTally tally;       // the last running tally (also of a cancelled run)
    double t_s = 0;        // belt time of the last event
    int frames_shown = 0;  // frames sent to the GUI
    int images_seen = 0;   // image events the cell sent
};

class ConveyorRunJob : public BackgroundJob {
    Q_OBJECT
  public:
    static constexpr double kMaxFramesPerSecond = 20;

    explicit ConveyorRunJob(QObject* parent = nullptr);
    ~ConveyorRunJob() override;

    const ConveyorOutcome& outcome() const { return outcome_; }

  public slots:
    // A bad setting is refused at once: outcome().error and finished(false), nothing started.
    void start(const visguide::ui::ConveyorRunRequest& request);

    // Starts building the cell of `cell` (null: the built-in sample cell) in the background if
    // it is not built yet, so that the first run starts at once.
    static void prepareCell(const std::shared_ptr<const CellDescription>& cell);

  signals:
    // The set-up before the first image: total 0 while the sample cell is built (first run only),
    // then done of total parts laid out on the belt.
    void setupProgress(int done, int total);
    void frameReady(const visguide::ui::ConveyorFrame& frame);
    void graspMade(const visguide::ui::ConveyorGrasp& grasp);
    void tallyChanged(const visguide::CellTally& tally, double t_s);

  private:
    void collect() override;

    std::shared_ptr<ConveyorOutcome> pending_;
    ConveyorOutcome outcome_;
};

}  // namespace visguide::ui

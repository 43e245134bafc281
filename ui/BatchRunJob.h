#pragma once
// BatchRunJob: the run page's batch: N random scenes with touching parts (RandomScene), each
// imaged and planned by the engine's PickPlanner one after the other, on a worker thread with
// progress per scene and cancel. It works on a copy of the cell and the classes read from the
// database when it starts, so the operator may keep teaching meanwhile. Progress (0 of N) shows
// at once; Cancel is honoured within a few milliseconds, set-up (installing the classes)
// included: each planning step runs on a pool of its own and the job waits for it in slices.
#include <QString>
#include <memory>

#include "BackgroundJob.h"

namespace visguide::ui {

class StudioSession;

struct BatchCounters {
    int scenes = 0;         // planned so far
    int parts = 0;          // put on the table
    int located = 0;        // instances the finder reported
    int picked = 0;         // with a grip both clear and reachable (CF)
    int no_clear_grip = 0;  // no grip passed the clear-grip test
    int unreachable = 0;    // a clear grip, but none the arm reaches
    double ms = 0;          // planning time, all scenes
};

struct BatchRequest {
    int scenes = 10;
    int parts_per_scene = 6;
    int touching_pairs = 2;
    unsigned seed = 1;  // scene k uses seed + k
};

struct BatchOutcome {
    bool ok = false;
    bool cancelled = false;
    QString error;
    BatchCounters counters;
};

class BatchRunJob : public BackgroundJob {
    Q_OBJECT
  public:
    explicit BatchRunJob(StudioSession* session, QObject* parent = nullptr);
    ~BatchRunJob() override { stop(); }

    const BatchOutcome& outcome() const { return outcome_; }
    // As of the last progress report (GUI thread).
    const BatchCounters& counters() const { return counters_; }

  public slots:
    // Refused with outcome.error (and finished(false)) when no class has a grip.
    void start(const BatchRequest& request);

  private:
    void collect() override;

    StudioSession* session_;
    std::shared_ptr<BatchOutcome> pending_;
    BatchOutcome outcome_;
    BatchCounters counters_;
};

}  // namespace visguide::ui

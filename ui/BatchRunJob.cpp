#include "BatchRunJob.h"

#include <QThread>
#include <QThreadPool>
#include <QtConcurrent>

#include "RandomScene.h"
#include "StudioCell.h"
#include "StudioPicking.h"
#include "StudioSession.h"
#include "store/ModelDatabase.h"

namespace visguide::ui {

namespace {
// The batch's planning steps run here, not on the job's own thread: the job waits for each in
// short slices, so Cancel is honoured at once even though PickPlanner has no cancel of its own
// (a step in flight finishes here and is thrown away). Its own pool, so that a step never waits
// behind the jobs (calibration, conveyor) holding the global pool's threads; destroyed, it waits
// for a step still in flight.
QThreadPool& planningPool() {
    static QThreadPool pool;
    return pool;
}
}  // namespace

BatchRunJob::BatchRunJob(StudioSession* session, QObject* parent)
    : BackgroundJob(parent), session_(session) {}

void BatchRunJob::start(const BatchRequest& request) {
    if (isRunning()) return;
    auto out = std::make_shared<BatchOutcome>();
    pending_ = out;
    counters_ = {};
    // Everything the worker needs, copied here on the GUI thread.
    const std::vector<PartClassRecord> classes =
        StudioPicking::pickable(session_->database().loadAll());
    if (classes.empty() || request.scenes < 1 || request.parts_per_scene < 1) {
        out->error = classes.empty()
                         ? tr("No class with a grip in the database: teach one first.")
                         : tr("A batch needs at least 1 scene of at least 1 part, got %1 of %2.")
                               .arg(request.scenes)
                               .arg(request.parts_per_scene);
        outcome_ = *out;
        emit finished(false);
        return;
    }
    StudioCell cell(session_->cell());
    cell.scene->fingers.clear();
    cell.scene->markers.clear();
    const Calibration calib = session_->calibration();
    const PickSettings settings = StudioPicking::settings(*cell.robot);
    const std::vector<std::string> names = session_->drawableClassNames();
    launch([this, cell = std::move(cell), calib, settings, classes, names, request, out](
               const std::atomic<bool>& cancel, const Report& report) {
        report(0, request.scenes);  // the bar is there from the start
        // Waits for a step on the planning pool in short slices: false when Cancel came first
        // (the step then finishes on its own and is thrown away).
        auto await = [&cancel](const auto& future) {
            while (!future.isFinished()) {
                if (cancel.load()) return false;
                QThread::msleep(10);
            }
            return true;
        };
        try {
            // Installing the classes (their search models) is set-up that may take a while.
            QFuture<std::shared_ptr<const PickPlanner>> making =
                QtConcurrent::run(&planningPool(), [calib, classes, settings] {
                    return std::make_shared<const PickPlanner>(calib, classes, settings);
                });
            BatchCounters c;
            std::shared_ptr<const PickPlanner> planner;
            for (int k = 0; k < request.scenes; ++k) {
                if (cancel.load() || (!planner && !await(making))) {
                    out->cancelled = true;
                    out->error = QStringLiteral("cancelled after %1 of %2 scenes")
                                     .arg(k)
                                     .arg(request.scenes);
                    break;
                }
                if (!planner) planner = making.result();  // rethrows what the constructor threw
                RandomScene::fill(*cell.scene, names, calib, request.parts_per_scene,
                                  request.seed + unsigned(k), request.touching_pairs);
                const cv::Mat image = cell.grab();
                QFuture<PickPlan> planning = QtConcurrent::run(
                    &planningPool(), [planner, image] { return planner->plan(image); });
                if (!await(planning)) {
                    out->cancelled = true;
                    out->error = QStringLiteral("cancelled after %1 of %2 scenes")
                                     .arg(k)
                                     .arg(request.scenes);
                    break;
                }
                const PickPlan plan = planning.result();
                c.scenes += 1;
                c.parts += int(cell.scene->parts.size());
                c.located += int(plan.instances.size());
                c.ms += plan.total_ms;
                for (const InstancePlan& ip : plan.instances) {
                    bool any_clear = false;
                    for (const GripPlan& g : ip.grips) any_clear = any_clear || g.clear;
                    if (ip.chosen >= 0)
                        ++c.picked;
                    else if (!any_clear)
                        ++c.no_clear_grip;
                    else
                        ++c.unreachable;
                }
                out->counters = c;
                post([this, c] { counters_ = c; });
                report(k + 1, request.scenes);
            }
            out->ok = !out->cancelled;
        } catch (const std::exception& e) {
            out->error = QString::fromStdString(e.what());
        }
        return out->ok;
    });
}

void BatchRunJob::collect() {
    if (pending_) {
        outcome_ = *pending_;
        counters_ = outcome_.counters;
    }
}

}  // namespace visguide::ui

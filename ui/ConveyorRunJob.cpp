#include "ConveyorRunJob.h"

#include <future>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "ConveyorFrameBuilder.h"
#include "FrameThrottle.h"
#include "RunPacer.h"
#include "cell/PickingCell.h"
#include "cell/SampleCell.h"
#include "cellfile/SampleCellDescription.h"

namespace visguide::ui {

namespace {

// Thrown from the cell's callbacks to stop it: PickingCell::run has no cancel of its own.
struct RunCancelled {};

// The cell of `visguide run` on `description`, built once per process and cell file on a thread
// of its own: training and teaching its three classes takes seconds, and every run after the
// first reuses it. A run waits for it in short slices so that Cancel is honoured during the
// build too; a cancelled run leaves the build going, for the next run.
std::shared_future<std::shared_ptr<const SampleCell>> sampleCell(
    const CellDescription& description) {
    static std::mutex mutex;
    static std::map<std::string, std::shared_future<std::shared_ptr<const SampleCell>>>
        cells;  // by source
    std::lock_guard<std::mutex> lock(mutex);
    std::shared_future<std::shared_ptr<const SampleCell>>& cell = cells[description.source];
    if (!cell.valid())
        cell = std::async(std::launch::async, [description] {
                   return std::make_shared<const SampleCell>(
                       SampleCell::build(description, {"COIN", "TE", "LIG"}));
               }).share();
    return cell;
}

// How often the set-up and run progress is posted to the GUI thread (the heartbeat is called
// far more often).
constexpr std::chrono::milliseconds kProgressInterval(50);

}  // namespace

ConveyorRunJob::ConveyorRunJob(QObject* parent) : BackgroundJob(parent) {
    qRegisterMetaType<ConveyorFrame>();
    qRegisterMetaType<ConveyorGrasp>();
    qRegisterMetaType<CellTally>();
}

ConveyorRunJob::~ConveyorRunJob() { stop(); }

void ConveyorRunJob::prepareCell(const std::shared_ptr<const CellDescription>& cell) {
    (void)sampleCell(cell ? *cell : sampleCellDescription());
}

void ConveyorRunJob::start(const ConveyorRunRequest& request) {
    if (isRunning()) return;
    auto out = std::make_shared<ConveyorOutcome>();
    pending_ = out;
    const QString problem = request.problem();
    if (!problem.isEmpty()) {
        out->error = problem;
        outcome_ = *out;
        emit finished(false);
        return;
    }
    auto throttle = std::make_shared<FrameThrottle>(kMaxFramesPerSecond, 2);
    launch([this, request, out, throttle](const std::atomic<bool>& cancel, const Report& report) {
        using Clock = std::chrono::steady_clock;
        CellTally latest;
        try {
            auto checkCancel = [&] {
                if (cancel.load()) throw RunCancelled{};
            };
            const auto building =
                sampleCell(request.cell ? *request.cell : sampleCellDescription());
            if (building.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
                post([this] { emit setupProgress(0, 0); });  // building the cell: no count yet
                while (building.wait_for(std::chrono::milliseconds(20)) !=
                       std::future_status::ready)
                    checkCancel();
            }
            const std::shared_ptr<const SampleCell> cell = building.get();
            checkCancel();
            PickingCellConfig cfg = request.cellConfig();
            const ConveyorFrameBuilder builder(
                *cell, SampleCell::shiftedCalibration(cell->calib, cfg.calib_error_mm),
                cfg.clear_grip_test);
            RunPacer pacer(request.pace);
            std::optional<CellEvent> held;  // the latest frame the throttle turned away
            Clock::time_point last_tally{};
            bool tally_pending = false;

            // The pacing wait, in short sleeps so that Cancel is felt within ~20 ms.
            auto waitUntilDue = [&](double t_s) {
                for (;;) {
                    checkCancel();
                    const Clock::duration d = pacer.delayFor(t_s, Clock::now());
                    if (d <= Clock::duration::zero()) return;
                    std::this_thread::sleep_for(
                        std::min<Clock::duration>(d, std::chrono::milliseconds(20)));
                }
            };
            auto postFrame = [&](const CellEvent& ev) {
                const ConveyorFrame frame = builder.build(ev);
                out->frames_shown++;
                post([this, frame, throttle] {
                    throttle->delivered();
                    emit frameReady(frame);
                });
            };
            auto postTally = [&](double t_s) {
                const CellTally t = latest;
                last_tally = Clock::now();
                tally_pending = false;
                post([this, t, t_s] { emit tallyChanged(t, t_s); });
            };

            cfg.on_event = [&](const CellEvent& ev) {
                waitUntilDue(ev.t_s);
                latest = ev.tally;
                out->tally = ev.tally;
                out->t_s = ev.t_s;
                const Clock::time_point now = Clock::now();
                if (ev.kind == CellEvent::Kind::Image) {
                    out->images_seen++;
                    if (throttle->admit(now)) {
                        postFrame(ev);
                        held.reset();
                    } else {
                        held = ev;
                        held->image = ev.image.clone();  // the cell reuses its buffer
                    }
                } else {
                    ConveyorGrasp g;
                    g.t_s = ev.t_s;
                    g.part_id = ev.part_id;
                    g.class_name = QString::fromStdString(ev.class_name);
                    g.grip_number = ev.grip + 1;
                    g.outcome = QString::fromStdString(ev.outcome);
                    g.grasp_error_mm = ev.grasp_error_mm;
                    g.tally = ev.tally;
                    post([this, g] { emit graspMade(g); });
                }
                tally_pending = true;
                if (now - last_tally >= throttle->interval()) postTally(ev.t_s);
            };
            int last_permille = -1;  // the bar only goes forward
            auto reportShare = [&](double share) {
                const int permille = int(share * 1000 + 0.5);
                if (permille <= last_permille) return;
                last_permille = permille;
                report(permille, 1000);
            };
            cfg.progress = [&](double share) {
                checkCancel();
                reportShare(share);
            };
            // Every step of the set-up and the run: Cancel is felt within one step, and the set-up
            // (laying out 100,000 parts takes a while) shows its progress as it goes.
            Clock::time_point last_beat{};
            cfg.heartbeat = [&](RunStage stage, double share) {
                checkCancel();
                const Clock::time_point now = Clock::now();
                if (now - last_beat < kProgressInterval) return;
                last_beat = now;
                if (stage == RunStage::LayingOut) {
                    const int parts = request.parts, laid = int(share * parts + 0.5);
                    post([this, laid, parts] { emit setupProgress(laid, parts); });
                } else {
                    reportShare(share);
                }
            };
            PickingCell picking(*cell, cfg);  // std::invalid_argument names a bad setting
            pacer.start(Clock::now());
            out->report = picking.run();
            if (held) {
                throttle->force(Clock::now());
                postFrame(*held);
            }
            if (tally_pending) postTally(out->t_s);
            out->ok = true;
        } catch (const RunCancelled&) {
            out->cancelled = true;
            out->error = QStringLiteral("cancelled at belt time %1 s").arg(out->t_s, 0, 'f', 1);
            post([this, t = out->tally, t_s = out->t_s] { emit tallyChanged(t, t_s); });
        } catch (const std::exception& e) {
            out->error = QString::fromStdString(e.what());
        }
        return out->ok;
    });
}

void ConveyorRunJob::collect() {
    if (pending_) outcome_ = *pending_;
}

}  // namespace visguide::ui

#include "ConveyorRunJob.h"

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

// The cell of `visguide run` on `description`, built once per process and cell file: training
// and teaching its three classes takes seconds, and every run after the first reuses it.
std::shared_ptr<const SampleCell> sampleCell(const CellDescription& description) {
    static std::mutex mutex;
    static std::map<std::string, std::shared_ptr<const SampleCell>> cells;  // by source
    std::lock_guard<std::mutex> lock(mutex);
    std::shared_ptr<const SampleCell>& cell = cells[description.source];
    if (!cell)
        cell = std::make_shared<const SampleCell>(
            SampleCell::build(description, {"COIN", "TE", "LIG"}));
    return cell;
}

}  // namespace

ConveyorRunJob::ConveyorRunJob(QObject* parent) : BackgroundJob(parent) {
    qRegisterMetaType<ConveyorFrame>();
    qRegisterMetaType<ConveyorGrasp>();
    qRegisterMetaType<CellTally>();
}

ConveyorRunJob::~ConveyorRunJob() { stop(); }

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
            const std::shared_ptr<const SampleCell> cell =
                sampleCell(request.cell ? *request.cell : sampleCellDescription());
            if (cancel.load()) throw RunCancelled{};
            PickingCellConfig cfg = request.cellConfig();
            const ConveyorFrameBuilder builder(
                *cell, SampleCell::shiftedCalibration(cell->calib, cfg.calib_error_mm),
                cfg.clear_grip_test);
            RunPacer pacer(request.pace);
            std::optional<CellEvent> held;  // the latest frame the throttle turned away
            Clock::time_point last_tally{};
            bool tally_pending = false;

            auto checkCancel = [&] {
                if (cancel.load()) throw RunCancelled{};
            };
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
            cfg.progress = [&](double share) {
                checkCancel();
                report(int(share * 1000 + 0.5), 1000);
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

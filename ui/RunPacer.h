#pragma once
// RunPacer: plays a simulated run at a chosen pace of its own belt time. The simulation runs
// many times faster than the belt (RunReport::sim_speedup); to watch it "in real time" each
// event is held back until the wall clock, counted from the start of the run, has caught up with
// the event's belt time divided by the pace. A late event (the simulation slower than the pace)
// is never held, and there is no catching up by skipping: the view shows every event it is
// given, just not early.
#include <chrono>

namespace visguide::ui {

class RunPacer {
  public:
    using Clock = std::chrono::steady_clock;

    // pace 1: real time; k > 1: k times faster than the belt; 0 (or below): unpaced.
    explicit RunPacer(double pace) : pace_(pace) {}

    bool paced() const { return pace_ > 0; }
    double pace() const { return pace_; }
    // Belt time 0 is due at `now`.
    void start(Clock::time_point now) { start_ = now; }
    // How long to wait at `now` before the event at belt time t_s is due; zero when unpaced or
    // already due.
    Clock::duration delayFor(double t_s, Clock::time_point now) const;

  private:
    double pace_;
    Clock::time_point start_{};
};

}  // namespace visguide::ui

#pragma once
// FrameThrottle: how many camera frames of a fast run reach the GUI. A simulated run can take
// images much faster than a screen is worth repainting, and every frame posted to the GUI thread
// is a full image in its event queue; so a frame is admitted only when at least 1 / max_per_s
// has passed since the last admitted one and fewer than max_in_flight admitted frames are still
// waiting to be shown (the GUI thread calls delivered() as it takes each one). A busy GUI thus
// slows the stream down instead of falling behind it.
//
// admit() is called on the worker thread only; delivered() on the GUI thread.
#include <atomic>
#include <chrono>

namespace visguide::ui {

class FrameThrottle {
  public:
    using Clock = std::chrono::steady_clock;

    explicit FrameThrottle(double max_per_s = 20, int max_in_flight = 2);

    // True: show this frame (it now counts as in flight).
    bool admit(Clock::time_point now);
    // A frame that must be shown whatever the rate (the last one of a run): counted in flight.
    void force(Clock::time_point now);
    // One admitted frame has been taken by the GUI.
    void delivered() { in_flight_.fetch_sub(1); }
    int inFlight() const { return in_flight_.load(); }
    Clock::duration interval() const { return interval_; }

  private:
    Clock::duration interval_;
    int max_in_flight_;
    std::atomic<int> in_flight_{0};
    bool any_ = false;
    Clock::time_point last_{};
};

}  // namespace visguide::ui

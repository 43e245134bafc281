#include "FrameThrottle.h"

#include <algorithm>

namespace visguide::ui {

FrameThrottle::FrameThrottle(double max_per_s, int max_in_flight)
    : interval_(std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(1.0 / std::max(max_per_s, 1e-3)))),
      max_in_flight_(std::max(1, max_in_flight)) {}

bool FrameThrottle::admit(Clock::time_point now) {
    if (any_ && now - last_ < interval_) return false;
    if (in_flight_.load() >= max_in_flight_) return false;
    any_ = true;
    last_ = now;
    in_flight_.fetch_add(1);
    return true;
}

void FrameThrottle::force(Clock::time_point now) {
    any_ = true;
    last_ = now;
    in_flight_.fetch_add(1);
}

}  // namespace visguide::ui

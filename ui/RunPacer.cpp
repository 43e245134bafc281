#include "RunPacer.h"

namespace visguide::ui {

RunPacer::Clock::duration RunPacer::delayFor(double t_s, Clock::time_point now) const {
    if (!paced() || !(t_s > 0)) return Clock::duration::zero();
    const auto due = start_ + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(t_s / pace_));
    return due > now ? due - now : Clock::duration::zero();
}

}  // namespace visguide::ui

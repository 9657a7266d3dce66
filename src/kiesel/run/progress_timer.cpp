#include "kiesel/run/progress_timer.hpp"

#include <algorithm>

namespace kiesel::run {

namespace {

using Seconds = std::chrono::duration<double>;

// Target wall time between two clock reads.
constexpr double kCheckSeconds = 0.02;

}  // namespace

ProgressTimer::ProgressTimer(Clock::duration interval, std::uint64_t first_step)
    : interval_(interval),
      last_check_(Clock::now()),
      last_report_(last_check_),
      steps_at_last_check_(first_step),
      next_check_(first_step + 1) {}

bool ProgressTimer::check(std::uint64_t step) {
    const Clock::time_point now = Clock::now();
    const double elapsed = Seconds(now - last_check_).count();
    if (elapsed > 0) {
        const double steps = static_cast<double>(step - steps_at_last_check_);
        // Grow at most 4x per check so that one fast burst (e.g. the first steps before contacts
        // form) cannot push the next clock read far into a slower phase.
        const double wanted = std::clamp(steps / elapsed * kCheckSeconds, 1.0, 4.0 * static_cast<double>(check_every_));
        check_every_ = static_cast<std::uint64_t>(wanted);
    }
    last_check_ = now;
    steps_at_last_check_ = step;
    next_check_ = step + check_every_;
    if (now - last_report_ < interval_) return false;
    last_report_ = now;
    return true;
}

}  // namespace kiesel::run

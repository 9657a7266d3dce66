#include "kiesel/run/run_control.hpp"

namespace kiesel::run {

namespace {

// How often a paused run looks at a stop asked for without a wake-up (from a signal handler).
constexpr std::chrono::milliseconds kPausedPoll{20};

}  // namespace

void RunControl::pause() {
    std::lock_guard lock(mutex_);
    pause_.store(true, std::memory_order_relaxed);
}

void RunControl::resume() {
    {
        std::lock_guard lock(mutex_);
        pause_.store(false, std::memory_order_relaxed);
    }
    resumed_.notify_all();
}

void RunControl::wait_while_paused() {
    std::unique_lock lock(mutex_);
    while (pause_requested() && !stop_requested()) resumed_.wait_for(lock, kPausedPoll);
}

}  // namespace kiesel::run

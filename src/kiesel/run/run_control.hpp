#pragma once
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>

namespace kiesel::run {

// How a caller steers a run from outside its thread: stop it, pause it, resume it. Every member
// is thread-safe. The time loop (Run::execute) looks at it before each step, so a stop always ends
// on a completed step (which is then saved), and a paused run waits between two steps: the
// results are bit for bit those of a run that never paused.
//
// request_stop() only stores a lock-free atomic, so a signal handler may call it (the CLI's SIGINT
// and SIGTERM handlers do). A paused run therefore also looks at the stop flag every few
// milliseconds rather than only when woken.
class RunControl {
public:
    void request_stop() noexcept { stop_.store(true, std::memory_order_relaxed); }
    bool stop_requested() const noexcept { return stop_.load(std::memory_order_relaxed); }

    void pause();
    void resume();
    bool pause_requested() const noexcept { return pause_.load(std::memory_order_relaxed); }

    // For the time loop: blocks while paused and no stop is requested.
    void wait_while_paused();

private:
    static_assert(std::atomic<bool>::is_always_lock_free, "request_stop() must be safe in a signal handler");
    std::atomic<bool> stop_{false};
    std::atomic<bool> pause_{false};
    std::mutex mutex_;
    std::condition_variable resumed_;
};

}  // namespace kiesel::run

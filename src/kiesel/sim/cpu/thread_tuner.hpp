#pragma once
#include <algorithm>
#include <cstdint>

namespace kiesel::sim {

// How many OpenMP threads the CPU engine's next step uses, at most the count asked for (or the
// cores). Results have the same bits for any thread count, so the engine may change it between
// any two steps; this picks the faster count from the step times, as the skin tuner picks the
// skin. Why: beside another busy process a thread that shares its core runs half the time, and
// every step's barriers wait for it (on 2 cores, 2 threads beside one busy loop took 10-19 %
// longer than 1 thread); and in a small scene two threads' fork, join and wake-ups cost more
// than the second core gives. Neither case can be told from the scene; both show in the times.
//
// The tuner measures a window of steps (rebuild steps left out: the skin tuner makes them come
// irregularly) with the count in use, then as many steps with its neighbour (half of it, or twice
// it when it is 1), then the count in use again, and judges the probe against the mean of the two
// windows around it, which cancels a cost that drifts as the flow changes (the hopper example's
// step costs three times as much 1 s into its run as at its start: judged against the window
// before it alone, one thread beside a busy process lost to two and the run stayed on two threads,
// 1.4 times as slow, for a second). It takes a higher count only if that was faster per step by
// more than kMargin, and a lower one unless it was slower by more than kMargin: fewer threads are
// the safe side. A window is at least kWindowSteps steps and kWindowSeconds long: the operating
// system shares a core in slices of a few milliseconds, and a window shorter than many slices
// measures the luck of the draw. A probe of more threads (the side that can be slow) ends early once its steps have
// taken longer than the count in use would have been allowed for the whole window, or half that
// before half its steps: it has lost, and a slow count (two threads beside a busy process may take
// several times as long a step) costs at most half a window's time, not its steps. Beside a busy
// process these probes are the lost time of `--threads 2` against `--threads 1` (bench/threads.sh).
// A probe of fewer threads runs its whole window, and is taken at once if it was no slower than
// the window before it (allowing kMargin); only otherwise is the count in use measured again.
// Then the tuner holds before it probes again, twice as long after each probe that changed nothing
// (from kFirstHold up to kLongestHold seconds): the load of a machine changes, so the probes never
// stop, and they cost at most about one window in kLongestHold.
class ThreadTuner {
public:
    static constexpr std::uint32_t kWindowSteps = 24;
    static constexpr double kWindowSeconds = 0.1, kMargin = 0.05;
    static constexpr double kFirstHold = 0.25, kLongestHold = 4;  // s

    // `most` threads at most; `enabled` false keeps `most` throughout.
    ThreadTuner(int most, bool enabled) : most_(std::max(1, most)), current_(most_), enabled_(enabled && most_ > 1) {}

    int threads() const { return phase_ == Phase::Probe ? probe_ : current_; }
    int chosen() const { return current_; }  // the count in use between probes
    bool probing() const { return phase_ == Phase::Probe; }
    int most() const { return most_; }

    // One step's wall seconds, taken with threads(), and whether the lists were rebuilt in it.
    void record(double seconds, bool rebuilt) {
        if (!enabled_) return;
        if (phase_ == Phase::Hold) {
            held_ += seconds;
            if (held_ >= hold_) start_window(Phase::Measure);
            return;
        }
        if (rebuilt) return;
        sum_ += seconds;
        ++steps_;
        if (phase_ == Phase::Measure) {
            if (steps_ < kWindowSteps || sum_ < kWindowSeconds) return;
            current_mean_ = sum_ / steps_;
            window_steps_ = steps_;
            window_seconds_ = sum_;
            probe_ = current_ > 1 ? std::max(1, current_ / 2) : std::min(most_, 2 * current_);
            start_window(Phase::Probe);
            return;
        }
        // Fewer threads are the safe side (they never wait for a thread that lost its core):
        // they are kept unless more are faster by kMargin, and taken unless slower by kMargin.
        const bool fewer = probe_ < current_;
        const double factor = fewer ? 1 + kMargin : 1 - kMargin;
        if (phase_ == Phase::Probe) {
            const double allowed = factor * current_mean_ * window_steps_;
            const bool lost = !fewer && (sum_ >= allowed || (sum_ >= 0.5 * allowed && 2 * steps_ < window_steps_));
            if (!lost && !window_done()) return;
            if (lost) {
                end_probe(false);
                return;
            }
            probe_mean_ = sum_ / steps_;
            // Fewer threads as fast as the window before: taken without another window of the
            // count in use (which may be the slow one). Anything else is judged after it.
            if (fewer && probe_mean_ <= factor * current_mean_)
                end_probe(true);
            else
                start_window(Phase::Remeasure);
            return;
        }
        if (!window_done()) return;
        end_probe(probe_mean_ <= factor * 0.5 * (current_mean_ + sum_ / steps_));
    }

    std::uint64_t switches() const { return switches_; }

private:
    enum class Phase { Hold, Measure, Probe, Remeasure };
    // A probe or a second measure is as long as the first measure in steps or, if its steps cost
    // more (the flow's cost grows), in seconds: the hopper's first window of 1,177 steps took 0.1 s
    // and the same number of steps 0.3 s a second later.
    bool window_done() const { return steps_ >= window_steps_ || (steps_ >= kWindowSteps && sum_ >= window_seconds_); }
    void end_probe(bool won) {
        if (won) {
            current_ = probe_;
            hold_ = kFirstHold;
            ++switches_;
        } else {
            hold_ = std::min(kLongestHold, 2 * hold_);
        }
        held_ = 0;
        phase_ = Phase::Hold;
    }
    void start_window(Phase p) {
        phase_ = p;
        sum_ = 0;
        steps_ = 0;
    }

    int most_, current_, probe_ = 1;
    std::uint32_t window_steps_ = 0;  // of the last measure window: the probe's length
    double window_seconds_ = 0;       // s, its time
    bool enabled_;
    // The first probe comes after a short hold: the first steps warm the caches.
    Phase phase_ = Phase::Hold;
    std::uint32_t steps_ = 0;
    double held_ = 0, hold_ = 0.05, sum_ = 0, current_mean_ = 0, probe_mean_ = 0;  // s
    std::uint64_t switches_ = 0;
};

}  // namespace kiesel::sim

#pragma once
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

#include "kiesel/run/progress_timer.hpp"

namespace kiesel::cli {

enum class ProgressMode {
    Bar,    // one line redrawn in place with \r (a terminal)
    Plain,  // a full line every ~10 s and at 100 %, no control characters (logs, batch jobs)
    None,
};

// Parses "auto" | "bar" | "plain" | "none"; "auto" picks Bar when `stream` is a terminal, else Plain.
ProgressMode progress_mode_from(const std::string& name, std::FILE* stream);

// What one progress line shows: the run library's progress report.
using ProgressSample = run::Progress;

// Progress display of the time loop, fed by the run's progress callback (run::RunCallbacks, which
// calls it at most every interval(): ~5 redraws per second on a terminal, a line every ~10 s in a
// log).
class ProgressReporter {
public:
    using Clock = std::chrono::steady_clock;

    ProgressReporter(ProgressMode mode, std::FILE* stream, std::uint64_t first_step, std::uint64_t last_step);

    bool enabled() const { return mode_ != ProgressMode::None; }
    Clock::duration interval() const { return interval_; }
    void show(const ProgressSample& sample);
    // Ends the display: a last update at `sample` (the plain mode prints it only at 100 %) and, for
    // the bar, a newline so that later output starts on a fresh line.
    void finish(const ProgressSample& sample);
    // Clears the bar line so that a message can be printed; the next show() redraws it.
    void interrupt_line();

private:
    std::string line(const ProgressSample& sample, bool with_bar) const;

    ProgressMode mode_;
    std::FILE* stream_;
    std::uint64_t first_step_;
    std::uint64_t last_step_;
    Clock::time_point start_;
    Clock::time_point last_show_;
    std::uint64_t steps_at_last_show_;
    double steps_per_second_ = 0;  // over the last display interval
    Clock::duration interval_;
    bool line_open_ = false;  // a bar line is on screen without its newline
};

}  // namespace kiesel::cli

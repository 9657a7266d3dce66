#pragma once
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

#include "kiesel/sim/simulator.hpp"

namespace kiesel::cli {

enum class ProgressMode {
    Bar,    // one line redrawn in place with \r (a terminal)
    Plain,  // a full line every ~10 s and at 100 %, no control characters (logs, batch jobs)
    None,
};

// Parses "auto" | "bar" | "plain" | "none"; "auto" picks Bar when `stream` is a terminal, else Plain.
ProgressMode progress_mode_from(const std::string& name, std::FILE* stream);

// What one progress line shows.
struct ProgressSample {
    double time = 0;      // s, simulated
    double end_time = 0;  // s
    std::uint64_t step = 0;
    std::uint64_t last_step = 0;
    sim::StepStats stats;
};

// Progress display of the time loop. The loop calls due() after every step; due() is cheap: it
// reads the clock only every `check_every_` steps, a number it adapts so that the clock is read
// about every 20 ms whatever a step costs (a step of a small scene takes well under a microsecond,
// so reading the clock every step would cost a measurable fraction). When due() returns true the
// loop builds a sample and calls show().
class ProgressReporter {
public:
    using Clock = std::chrono::steady_clock;

    ProgressReporter(ProgressMode mode, std::FILE* stream, std::uint64_t first_step, std::uint64_t last_step);

    bool due(std::uint64_t step);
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
    Clock::time_point last_check_;
    Clock::time_point last_show_;
    std::uint64_t steps_at_last_check_;
    std::uint64_t steps_at_last_show_;
    std::uint64_t check_every_ = 1;
    std::uint64_t next_check_;
    double steps_per_second_ = 0;  // over the last display interval
    Clock::duration interval_;
    bool line_open_ = false;  // a bar line is on screen without its newline
};

// "1 h 02 min", "3 min 20 s", "12 s": for ETAs and wall times.
std::string format_duration(double seconds);

}  // namespace kiesel::cli

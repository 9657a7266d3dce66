#pragma once
#include <chrono>
#include <cstdint>
#include <vector>

#include "kiesel/sim/simulator.hpp"

namespace kiesel::run {

// What a progress callback (RunCallbacks::on_progress) is told.
struct Progress {
    double time = 0;      // s, simulated
    double end_time = 0;  // s, the run's end
    std::uint64_t step = 0;
    std::uint64_t first_step = 0;  // where the time loop started (0, or the step resumed from)
    std::uint64_t last_step = 0;
    double loop_seconds = 0;  // wall time since the time loop started
    sim::StepStats stats;
    // The scene's monitors at the latest frame they were evaluated on (time first, in the order of
    // the monitors' table); empty without monitors and before the first row.
    std::vector<double> monitors;
};

// When the time loop reports progress: due() runs after every step and is cheap. It reads the
// clock only every `check_every_` steps, a number it adapts so that the clock is read about every
// 20 ms whatever a step costs (a step of a small scene takes well under a microsecond, so reading
// the clock every step would cost a measurable fraction), and says true when `interval` of wall
// time has passed since the last report.
class ProgressTimer {
public:
    using Clock = std::chrono::steady_clock;

    ProgressTimer(Clock::duration interval, std::uint64_t first_step);

    bool due(std::uint64_t step) {
        if (step < next_check_) return false;
        return check(step);
    }

private:
    bool check(std::uint64_t step);

    Clock::duration interval_;
    Clock::time_point last_check_;
    Clock::time_point last_report_;
    std::uint64_t steps_at_last_check_;
    std::uint64_t check_every_ = 1;
    std::uint64_t next_check_;
};

}  // namespace kiesel::run

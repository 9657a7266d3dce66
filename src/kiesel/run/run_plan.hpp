#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "kiesel/core/scene.hpp"

namespace kiesel::run {

// The schedule of a run, in steps: counting save points in steps (not by adding save_interval to a
// time) keeps frame times exact multiples of dt, with no floating drift over millions of steps.
struct RunPlan {
    std::uint64_t first_step = 0;  // 0, or the step a resumed run continues from
    std::uint64_t last_step = 0;   // llround(end_time / dt), at least 1 and at most kMaxSteps
    // max(1, llround(save_interval / dt)); last_step when save_interval reaches end_time (then only
    // the first and the last frame are saved).
    std::uint64_t save_every = 1;
    int threads = 1;             // OpenMP threads the simulator will use (fewer than asked for small scenes)
    std::string device = "cpu";  // engine: cpu, gpu or device-host
    std::string output;          // results file
    // The monitors' table (monitor_log.hpp: the output's stem + _monitors.csv); "" when the scene
    // names no monitors.
    std::string monitors_output;

    // Frames this run writes: its first (t = 0 or the state resumed from), every save_every steps
    // after it, and the last step.
    std::size_t expected_frames() const;
    std::uint64_t steps() const { return last_step - first_step; }  // steps this run does
};

// The most steps a run may count: 2^53, so that every step number is exact in a double and
// step * dt loses nothing to the step's rounding.
inline constexpr std::uint64_t kMaxSteps = std::uint64_t{1} << 53;

// Where a run's end time comes from, for the messages: the scene's simulation.end_time, or the
// --until option (RunOptions::until) that replaced it.
enum class EndTimeSource { Scene, Until };

// Throws InputError(scene.source_file, 0, field, why) for a schedule that cannot run: end_time /
// time_step not below kMaxSteps (or not a number) or rounding to 0 steps; `field` is
// "simulation.end_time" or "--until" (by `end`).
RunPlan make_run_plan(const Scene& scene, int requested_threads, std::string device, std::string output,
                      std::uint64_t first_step = 0, EndTimeSource end = EndTimeSource::Scene);

// One line: particles, walls and triangles, materials, dt, end time, the steps and frames of this
// run (from the step resumed from), save interval, threads, output.
std::string start_line(const Scene& scene, const RunPlan& plan);

}  // namespace kiesel::run

#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "kiesel/core/scene.hpp"

namespace kiesel::run {

// The schedule of a run, in steps: counting save points in steps (not by adding save_interval to a
// time) keeps frame times exact multiples of dt, with no floating drift over millions of steps.
struct RunPlan {
    std::uint64_t last_step = 0;   // llround(end_time / dt)
    std::uint64_t save_every = 1;  // max(1, llround(save_interval / dt))
    int threads = 1;               // OpenMP threads the simulator will use (fewer than asked for small scenes)
    std::string device = "cpu";    // engine: cpu, gpu or device-host
    std::string output;            // results file

    // Frames a complete run writes: t = 0, every save_every steps, and the last step.
    std::size_t expected_frames() const;
};

RunPlan make_run_plan(const Scene& scene, int requested_threads, std::string device, std::string output);

// One line: particles, walls and triangles, materials, dt, end time, save interval, threads, output.
std::string start_line(const Scene& scene, const RunPlan& plan);

}  // namespace kiesel::run

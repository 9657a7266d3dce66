#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "kiesel/core/scene.hpp"

namespace kiesel::cli {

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

// What `kiesel run` reports at the end, as text and as JSON (--summary-json).
struct RunSummary {
    bool completed = false;  // false: interrupted by a signal
    std::uint64_t particles = 0;
    std::uint64_t steps = 0;
    double simulated_time = 0;  // s, reached
    std::size_t frames = 0;
    double loop_seconds = 0;  // wall time of the time loop
    double wall_seconds = 0;  // wall time of the whole command (reading, setup, loop, closing)
    std::uint64_t contacts_pp = 0;
    std::uint64_t contacts_pw = 0;
    std::uint64_t lost_particles = 0;
    std::uint64_t verlet_rebuilds = 0;
    double skin = 0;                           // m
    double skin_memory_cap = 0;                // m, the largest skin the device memory limit allowed; 0 = never capped
    std::size_t device_memory_bytes = 0;       // the device engine's memory at the end (0 on the CPU engine)
    std::size_t device_memory_peak_bytes = 0;  // ... and its peak
    int threads = 1;
    std::string device = "cpu";
    std::string output;

    // N * steps / loop_seconds; 0 when the loop took no measurable time.
    double particle_steps_per_second() const;
};

std::string summary_text(const RunSummary& summary);  // multi-line, ends with a newline
std::string summary_json(const RunSummary& summary);  // one JSON object, ends with a newline

}  // namespace kiesel::cli

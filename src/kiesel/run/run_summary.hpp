#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace kiesel::run {

// What a run reports at its end (Run::execute). The text and JSON forms are the library's so that
// every caller shows the same thing: the CLI prints the text and writes the JSON (--summary-json),
// a GUI can show the text, a Python module can hand the JSON's keys to scripts.
struct RunSummary {
    bool completed = false;   // false: stopped by RunControl::request_stop (the CLI: a signal)
    std::string stop_reason;  // a stop criterion the run met before end_time (simulation.stop_when); "" none
    std::uint64_t particles = 0;
    std::uint64_t steps = 0;       // steps done by this run: final_step - first_step
    std::uint64_t first_step = 0;  // 0, or the step a resumed run continued from
    std::uint64_t final_step = 0;  // the step reached
    double simulated_time = 0;     // s, reached
    std::size_t frames = 0;
    double loop_seconds = 0;  // wall time of the time loop
    double wall_seconds = 0;  // wall time from the start of the setup to the closed file (reading, setup, loop)
    std::uint64_t contacts_pp = 0;
    std::uint64_t contacts_pw = 0;
    std::uint64_t lost_particles = 0;
    std::uint64_t bonds = 0;         // solid bonds of the scene
    std::uint64_t broken_bonds = 0;  // of those, broken at the last saved frame (the end state)
    std::uint64_t verlet_rebuilds = 0;
    double skin = 0;                           // m
    double skin_memory_cap = 0;                // m, the largest skin the device memory limit allowed; 0 = never capped
    std::size_t device_memory_bytes = 0;       // the device engine's memory at the end (0 on the CPU engine)
    std::size_t device_memory_peak_bytes = 0;  // ... and its peak
    int threads = 1;
    std::string device = "cpu";
    std::string output;
    std::string monitors;  // the monitors' table (docs/analysis.md "Monitors"); "" when the scene has none

    // N * steps / loop_seconds (this run's steps); 0 when the loop took no measurable time.
    double particle_steps_per_second() const;
};

std::string summary_text(const RunSummary& summary);  // multi-line, ends with a newline
std::string summary_json(const RunSummary& summary);  // one JSON object, ends with a newline

// "1 h 02 min", "3 min 20 s", "12 s": for ETAs and wall times.
std::string format_duration(double seconds);

}  // namespace kiesel::run

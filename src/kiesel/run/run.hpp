#pragma once
// The run protocol, for every program that runs a scene (the CLI, a GUI, a Python module): the
// results file and its save cadence, the writer thread, stop and pause, progress and per-frame
// callbacks, the last good state after a blow-up, the end summary. docs/run-library.md shows it in
// use.
//
//     run::RunSetup setup = run::setup_run("hopper.yaml", {.output = "hopper.h5"});  // SetupError
//     run::Run run(std::move(setup));   // creates the results file and the engine
//     run::RunControl control;          // another thread may stop or pause the run
//     run::RunSummary summary = run.execute(control, {.on_frame = [](const Frame& f) { ... }});
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "kiesel/core/frame.hpp"
#include "kiesel/run/progress_timer.hpp"
#include "kiesel/run/run_control.hpp"
#include "kiesel/run/run_setup.hpp"
#include "kiesel/run/run_summary.hpp"
#include "kiesel/sim/simulator.hpp"

namespace kiesel::run {

// What a caller hears while a run goes on. Every callback is called from the thread that runs
// Run::execute, between two steps (the engine waits meanwhile: keep them short; copy what another
// thread needs). An exception thrown by a callback ends the run as a failed write would
// (RunFailure, the file keeps the frames saved before).
struct RunCallbacks {
    // Every saved frame, after it went to the results file's writer thread: the first (t = 0 or
    // the state resumed from), one every save interval, the last, the state at a stop, and the
    // last good state recomputed after a blow-up.
    std::function<void(const Frame&)> on_frame;
    // Progress, at most once per `progress_interval` of wall time, and once at the end of the time
    // loop with `final` true (before the state at a stop is saved and the file closed).
    std::function<void(const Progress&, bool final)> on_progress;
    std::chrono::steady_clock::duration progress_interval = std::chrono::milliseconds(200);
    // Warnings found while running (the device memory limit holds the skin down), once each.
    std::function<void(const std::string&)> on_warning;
    // The run has paused (RunControl::pause) after the step in `progress`; it waits for resume().
    std::function<void(const Progress&)> on_pause;
};

// The state after a blow-up, recomputed from the last saved frame and saved as the file's last one.
struct LastGoodState {
    double time = 0;  // s
    std::uint64_t step = 0;
};

// A run that failed while running: the state blew up (SimulationError), the device memory did not
// suffice (DeviceMemoryError), or a write failed. what() is the cause's message. The results file is
// closed and keeps the frames saved before (outcome().frames_written); after a blow-up its last frame is
// the last good state where that could be recomputed.
class RunFailure : public std::runtime_error {
public:
    enum class Cause { BlowUp, DeviceMemory, Other };

    struct Outcome {
        std::string output;  // the results file
        std::size_t frames_written = 0;
        std::optional<LastGoodState> last_good_state;  // after a blow-up, when it could be recomputed
        std::string recovery_error;                    // why the last good state could not be recomputed ("" otherwise)
        std::string close_error;                       // why closing the results file failed ("" when it did not)
    };

    RunFailure(const std::string& what, Cause cause, Outcome outcome)
        : std::runtime_error(what), cause_(cause), outcome_(std::move(outcome)) {}

    Cause cause() const { return cause_; }
    const Outcome& outcome() const { return outcome_; }

private:
    Cause cause_;
    Outcome outcome_;
};

// One run of a scene: made from a RunSetup, it holds the results file and the engine. Movable, not
// copyable. Construct and execute it in the same thread (a GUI: its worker thread); other threads
// talk to it through the RunControl only.
class Run {
public:
    // Creates the results file (replacing one at plan().output; in SWMR mode a live reader can
    // follow it) and then the engine. Throws InputError when the file cannot be created or the
    // engine refuses the scene (the CLI's exit code 2), another std::exception when the engine
    // cannot start (no GPU: exit code 1); a results file made before the failure is removed.
    explicit Run(RunSetup setup);
    ~Run();
    Run(Run&&) noexcept;
    Run& operator=(Run&&) noexcept;

    const Scene& scene() const;
    const RunPlan& plan() const;
    std::uint64_t first_step() const;  // 0, or the step resumed from
    const RunSetup& setup() const;

    // Runs from the first step to plan().last_step, or until `control` asks to stop (checked
    // before each step: the run then saves the state of the last completed step). Saves frames at
    // the plan's cadence, closes the file and returns the summary (completed = false after a stop).
    // Throws RunFailure; after a blow-up it first recomputes and saves the last good state. Once
    // per Run (std::logic_error after).
    RunSummary execute(RunControl& control, const RunCallbacks& callbacks = {});

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace kiesel::run

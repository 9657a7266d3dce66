// `kiesel run`: reads a scene, runs it to its end time and writes the results file.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <system_error>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "async_writer.hpp"
#include "commands.hpp"
#include "disk_check.hpp"
#include "exit_codes.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/io/results/results_writer.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "kiesel/sim/initial_checks.hpp"
#include "kiesel/sim/law_tables.hpp"
#include "kiesel/sim/scene_checks.hpp"
#include "kiesel/sim/simulator.hpp"
#include "progress.hpp"
#include "resume.hpp"
#include "run_report.hpp"
#include "signals.hpp"

namespace kiesel::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct RunOptions {
    std::string scene;
    std::string output;
    int threads = 0;
    std::string device;  // empty: the scene's simulation.device
    bool quiet = false;
    std::string progress = "auto";
    std::string summary_json;
    std::string resume;                     // results file to continue
    double until = -1;                      // s; < 0: the scene's end time
    std::uint64_t device_memory_limit = 0;  // bytes; 0 = automatic (SimulatorOptions)
};

sim::SimulatorOptions simulator_options(const RunOptions& o, const std::string& device) {
    sim::SimulatorOptions options{o.threads, sim::parse_backend(device)};
    options.device_memory_limit = o.device_memory_limit;
    return options;
}

// Says once that the device memory limit holds the skin down (a slower run, same results).
void warn_if_skin_capped(const sim::Simulator& sim, bool& warned) {
    if (warned) return;
    const double cap = sim.stats().skin_memory_cap;
    if (cap <= 0) return;
    warned = true;
    spdlog::warn(
        "device memory limit: the Verlet skin is held at or below {:.4g} m at t = {:.6g} s, since the lists "
        "of a larger one would not fit (results do not change; steps may be slower)",
        cap, sim.time());
}

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string default_output(const std::string& scene_path) { return fs::path(scene_path).stem().string() + ".h5"; }

bool same_file(const std::string& a, const std::string& b) {
    std::error_code ec;
    return fs::equivalent(a, b, ec) && !ec;
}

ProgressSample sample_of(const sim::Simulator& sim, const Scene& scene, const RunPlan& plan) {
    return {sim.time(), scene.end_time, sim.step_count(), plan.last_step, sim.stats()};
}

const char* signal_name(int signal_number) {
    switch (signal_number) {
        case SIGINT:
            return "SIGINT";
        case SIGTERM:
            return "SIGTERM";
        default:
            return "a signal";
    }
}

// A file the writer created but that holds no frame is of no use and would look like a result.
void remove_empty_results(io::ResultsWriter& writer) {
    const std::string path = writer.path();
    try {
        writer.close();
    } catch (const std::exception&) {
        // The file goes anyway.
    }
    std::error_code ec;
    fs::remove(path, ec);
}

// After a blow-up in the step after `failed_at`, the state just before it
// is recomputed exactly from the last saved frame (a restart is bitwise
// faithful) and saved, so the file ends on the last good state.
void save_last_good_state(const Scene& scene, const sim::SimulatorOptions& options, const Frame& last_saved,
                          std::uint64_t failed_at, io::ResultsWriter& writer) {
    if (!last_saved.history.valid || failed_at <= last_saved.step) return;
    try {
        sim::Simulator replay(scene, options, last_saved);
        while (replay.step_count() < failed_at) replay.step();
        writer.write_frame(replay.frame());
        spdlog::error("saved the last good state, t = {:g} s (step {}), as the last frame", replay.time(),
                      replay.step_count());
    } catch (const std::exception& e) {
        spdlog::error("could not recompute the last good state: {}", e.what());
    }
}

int run_scene(const RunOptions& o) {
    const Clock::time_point command_start = Clock::now();

    if (o.resume.empty() == o.scene.empty()) {
        spdlog::error("give either a SCENE or --resume FILE");
        return kExitBadInput;
    }
    Scene scene;
    std::optional<ResumePoint> resume;
    try {
        if (o.resume.empty()) {
            scene = io::read_scene(o.scene);
        } else {
            resume = load_resume_point(o.resume);
            scene = resume->scene;
        }
    } catch (const InputError& e) {
        spdlog::error("{}", e.what());
        return kExitBadInput;
    }
    for (const std::string& w : sim::scene_warnings(scene)) spdlog::warn("{}", w);
    if (!resume) {  // a resumed state is the run's own, not an initial one
        const sim::InitialCheck check = sim::check_initial_state(scene, o.threads);
        for (const std::string& w : check.warnings) spdlog::warn("{}", w);
        for (const std::string& e : check.errors) spdlog::error("{}: {}", o.scene, e);
        if (!check.errors.empty()) return kExitBadInput;
    }
    if (o.until >= 0) scene.end_time = o.until;

    const std::string input = o.resume.empty() ? o.scene : o.resume;
    const std::string default_out =
        o.resume.empty() ? default_output(o.scene) : fs::path(o.resume).stem().string() + "_resumed.h5";
    const RunPlan plan = make_run_plan(scene, o.threads, o.device.empty() ? scene.device : o.device,
                                       o.output.empty() ? default_out : o.output);
    if (resume && plan.last_step <= resume->frame.step) {
        spdlog::error("{}: the run already reached t = {:g} s; give a later --until", o.resume, resume->frame.time);
        return kExitBadInput;
    }
    if (same_file(plan.output, input)) {
        spdlog::error("{}: the output file is the input file; choose another with -o", plan.output);
        return kExitBadInput;
    }
    if (const std::string full = disk_space_problem(scene, plan.expected_frames(), plan.output); !full.empty()) {
        spdlog::error("{}", full);
        return kExitBadInput;
    }

    // Everything that can fail because of a path is checked before the (possibly long) run.
    std::ofstream json_file;
    if (!o.summary_json.empty()) {
        json_file.open(o.summary_json, std::ios::out | std::ios::trunc);
        if (!json_file) {
            spdlog::error("{}: cannot create the summary file", o.summary_json);
            return kExitBadInput;
        }
    }
    // A failed run leaves no summary file: an empty one would read as a broken benchmark, a stale one as a result.
    const auto discard_summary = [&] {
        if (!json_file.is_open()) return;
        json_file.close();
        std::error_code ec;
        fs::remove(o.summary_json, ec);
    };
    std::optional<io::ResultsWriter> writer;
    try {
        // The optional data the engines save (temperatures, contact aux values): in SWMR mode the
        // file gets its datasets now, before the first frame.
        const sim::LawTables laws = sim::make_law_tables(scene);
        writer.emplace(plan.output, scene, io::ResultsContents{laws.temperatures, laws.aux, laws.aux});
    } catch (const InputError& e) {
        discard_summary();
        spdlog::error("{}", e.what());
        return kExitBadInput;
    }

    std::unique_ptr<sim::Simulator> sim;
    try {
        const sim::SimulatorOptions options = simulator_options(o, plan.device);
        sim = resume ? std::make_unique<sim::Simulator>(scene, options, resume->frame)
                     : std::make_unique<sim::Simulator>(scene, options);
    } catch (const InputError& e) {
        remove_empty_results(*writer);
        discard_summary();
        spdlog::error("{}", e.what());
        return kExitBadInput;
    } catch (const std::exception& e) {
        remove_empty_results(*writer);
        discard_summary();
        spdlog::error("{}", e.what());
        return kExitRuntimeError;
    }

    if (!o.quiet) {
        fmt::print("{}\n", start_line(scene, plan));
        std::fflush(stdout);
    }

    const ProgressMode mode = o.quiet ? ProgressMode::None : progress_mode_from(o.progress, stderr);
    ProgressReporter progress(mode, stderr, sim->step_count(), plan.last_step);
    bool interrupted = false;
    double loop_seconds = 0;
    Frame last_frame;  // the last saved state, to recover the last good one after a blow-up
    bool skin_cap_warned = false;
    install_stop_handlers();
    try {
        // Compression and I/O on a writer thread, overlapping the steps; unwinding an error out of
        // this block first writes what is queued and joins the thread (async_writer.hpp).
        AsyncWriter saver(*writer);
        last_frame = sim->frame();
        saver.write(last_frame);  // t = 0, or the state resumed from
        std::uint64_t last_saved = sim->step_count();
        const Clock::time_point loop_start = Clock::now();
        while (sim->step_count() < plan.last_step) {
            // Checked before each step: a stop always ends on a completed step.
            if (stop_requested()) {
                interrupted = true;
                break;
            }
            sim->step();
            const std::uint64_t k = sim->step_count();
            if (k % plan.save_every == 0 || k == plan.last_step) {
                last_frame = sim->frame();
                saver.write(last_frame);
                last_saved = k;
                warn_if_skin_capped(*sim, skin_cap_warned);
            }
            if (progress.due(k)) progress.show(sample_of(*sim, scene, plan));
        }
        loop_seconds = seconds_since(loop_start);
        progress.finish(sample_of(*sim, scene, plan));
        if (interrupted && last_saved != sim->step_count()) saver.write(sim->frame());
        saver.finish();
        writer->close();
        remove_stop_handlers();
    } catch (const std::exception& e) {
        // SimulationError (the state blew up) or a failed write: the frames already written are
        // complete on disk (the writer flushes each one), so close and keep the file.
        remove_stop_handlers();
        discard_summary();
        progress.interrupt_line();
        spdlog::error("{}", e.what());
        // A blow-up: recompute and save the last good state. Not for a memory error: the state is
        // sound, and the same lists would not fit again.
        if (dynamic_cast<const SimulationError*>(&e) != nullptr &&
            dynamic_cast<const DeviceMemoryError*>(&e) == nullptr)
            save_last_good_state(scene, simulator_options(o, plan.device), last_frame, sim->step_count(), *writer);
        try {
            writer->close();
        } catch (const std::exception& close_error) {
            spdlog::error("{}: closing the results file failed: {}", plan.output, close_error.what());
        }
        const auto frames = writer->frames_written();
        spdlog::error("the results file {} holds the {} frame{} saved before the error", plan.output, frames,
                      frames == 1 ? "" : "s");
        return kExitRuntimeError;
    }

    if (interrupted)
        spdlog::warn("interrupted by {} at t = {:g} s (step {} of {}); saved the state and closed {}",
                     signal_name(stop_signal()), sim->time(), sim->step_count(), plan.last_step, plan.output);

    const sim::StepStats stats = sim->stats();
    RunSummary summary;
    summary.completed = !interrupted;
    summary.particles = scene.particles.size();
    summary.steps = sim->step_count();
    summary.simulated_time = sim->time();
    summary.frames = writer->frames_written();
    summary.loop_seconds = loop_seconds;
    summary.contacts_pp = stats.contacts_pp;
    summary.contacts_pw = stats.contacts_pw;
    summary.lost_particles = stats.lost_particles;
    summary.verlet_rebuilds = stats.verlet_rebuilds;
    summary.skin = stats.skin;
    summary.skin_memory_cap = stats.skin_memory_cap;
    const sim::DeviceMemory memory = sim->device_memory();
    summary.device_memory_bytes = memory.current_bytes;
    summary.device_memory_peak_bytes = memory.peak_bytes;
    summary.threads = plan.threads;
    summary.device = plan.device;
    summary.output = plan.output;
    summary.wall_seconds = seconds_since(command_start);

    if (!o.quiet) fmt::print("{}", summary_text(summary));
    if (json_file.is_open()) {
        json_file << summary_json(summary);
        json_file.close();
        if (!json_file) {
            spdlog::error("{}: writing the summary failed", o.summary_json);
            return kExitRuntimeError;
        }
    }
    return interrupted ? kExitInterrupted : kExitOk;
}

}  // namespace

void add_run_command(CLI::App& app, CommandAction& action) {
    auto o = std::make_shared<RunOptions>();
    CLI::App* cmd = app.add_subcommand("run", "Run a scene file and write the results (HDF5)");
    cmd->add_option("SCENE", o->scene, "Scene file (YAML); not with --resume");
    cmd->add_option("--resume", o->resume,
                    "Continue the run saved in this results file from its last frame, bit for bit as if it had "
                    "not stopped; writes a new file (default: FILE's stem + _resumed.h5)")
        ->type_name("FILE");
    cmd->add_option("--until", o->until, "Stop at this time instead of the scene's end time")
        ->type_name("T")
        ->check(CLI::PositiveNumber);
    cmd->add_option("-o,--output", o->output,
                    "Results file (replaced if it exists); default: SCENE's stem + .h5 in the current directory")
        ->type_name("FILE");
    cmd->add_option("-t,--threads", o->threads, "OpenMP threads; 0 = OpenMP's default (OMP_NUM_THREADS or all cores)")
        ->type_name("N")
        ->check(CLI::Range(0, 4096))
        ->capture_default_str();
    cmd->add_option("-d,--device", o->device,
                    "Engine: cpu (OpenMP), gpu (CUDA), device-host (the GPU engine on the CPU, for testing); "
                    "default: the scene's simulation.device, else cpu")
        ->type_name("DEVICE")
        ->check(CLI::IsMember({"cpu", "gpu", "device-host"}));
    cmd->add_option("--device-memory-limit", o->device_memory_limit,
                    "Device memory the GPU engine may use, e.g. 20GB or 512MiB (kB = 1000 B, KiB = 1024 B); the "
                    "Verlet skin is lowered when a larger one's lists would not fit. Default: 90 % of the GPU "
                    "memory free at the start (none for device-host)")
        ->type_name("SIZE")
        ->transform(CLI::AsSizeValue(true));
    cmd->add_flag("-q,--quiet", o->quiet, "Print only warnings and errors (no start line, progress or summary)");
    cmd->add_option("--progress", o->progress,
                    "Progress on stderr: bar (redrawn line), plain (a line per 10 s), none; auto: bar on a terminal")
        ->type_name("MODE")
        ->check(CLI::IsMember({"auto", "bar", "plain", "none"}))
        ->capture_default_str();
    cmd->add_option("--summary-json", o->summary_json, "Also write the summary as a JSON object to FILE (for scripts)")
        ->type_name("FILE");
    cmd->footer(
        "Runs the scene (docs/scene.md) from t = 0 to its end time and saves the state at t = 0, every save\n"
        "interval and at the end time to an HDF5 results file, which can be read while the run goes on.\n"
        "Ctrl-C (SIGINT) or SIGTERM stops after the current step, saves that state, closes the file and exits\n"
        "with code 130; a second Ctrl-C kills at once (frames saved so far stay readable).\n"
        "\n"
        "Examples:\n"
        "  kiesel run hopper.yaml                      writes hopper.h5\n"
        "  kiesel run hopper.yaml -o out/hopper.h5 --threads 8\n"
        "  kiesel run hopper.yaml --device gpu\n"
        "  kiesel run hopper.yaml --device gpu --device-memory-limit 20GB\n"
        "  kiesel run hopper.yaml --until 0.5        stop early at t = 0.5 s\n"
        "  kiesel run --resume hopper.h5              continue to the end: hopper_resumed.h5\n"
        "  kiesel file merge hopper.h5 hopper_resumed.h5 -o whole.h5\n"
        "  kiesel run hopper.yaml --progress plain --summary-json bench.json > run.log");
    cmd->callback([o, &action] { action = [o] { return run_scene(*o); }; });
}

}  // namespace kiesel::cli

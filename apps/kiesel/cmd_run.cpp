// `kiesel run`: parses the options, runs the scene with the run library (kiesel/run/run.hpp) and
// prints what it reports; maps its errors to the exit codes.
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <system_error>
#include <utility>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/run/run.hpp"
#include "option_values.hpp"
#include "progress.hpp"
#include "signals.hpp"

namespace kiesel::cli {

namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kMaxThreads = 4096;  // --threads: far above any machine's cores, far below INT_MAX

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

// Whether `a` and `b` name the same file: the same file on disk, or, for a file not made yet, the
// same path once the symbolic links of its existing part are followed and "." and ".." dropped
// (`-o d.h5 --summary-json ./d.h5` before d.h5 exists).
bool same_path(const std::string& a, const std::string& b) {
    std::error_code ec;
    if (fs::equivalent(a, b, ec) && !ec) return true;
    // Absolute first: weakly_canonical leaves a relative path none of whose parts exists relative.
    const fs::path ca = fs::weakly_canonical(fs::absolute(a), ec);
    if (ec) return false;
    const fs::path cb = fs::weakly_canonical(fs::absolute(b), ec);
    return !ec && ca == cb;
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

int run_scene(const RunOptions& o) {
    if (o.resume.empty() == o.scene.empty()) {
        spdlog::error("give either a SCENE or --resume FILE");
        return kExitBadInput;
    }
    run::RunOptions options;
    options.output = o.output;
    options.threads = o.threads;
    options.device = o.device;
    options.until = o.until;
    options.device_memory_limit = o.device_memory_limit;
    std::optional<run::RunSetup> setup;
    try {
        setup = o.resume.empty() ? run::setup_run(o.scene, options) : run::setup_resume(o.resume, options);
    } catch (const run::SetupError& e) {
        for (const std::string& w : e.warnings()) spdlog::warn("{}", w);
        for (const std::string& message : e.errors()) spdlog::error("{}", message);
        return kExitBadInput;
    } catch (const std::bad_alloc&) {
        // Lattices and the initial checks say what they were making; this is the rest (a huge CSV).
        spdlog::error(
            "out of memory while reading {} (the memory check comes after the scene is read); use "
            "fewer particles or a machine with more memory",
            o.resume.empty() ? o.scene : o.resume);
        return kExitRuntimeError;
    }
    for (const std::string& w : setup->warnings) spdlog::warn("{}", w);
    const std::string output = setup->plan.output;

    // Everything that can fail because of a path is checked before the (possibly long) run.
    std::ofstream json_file;
    if (!o.summary_json.empty()) {
        // Checked before the summary file is created (and truncated): it must not be an input or the output.
        const std::pair<std::string, const char*> taken[] = {
            {setup->input, o.resume.empty() ? "the scene file" : "the --resume input"}, {output, "the results file"}};
        for (const auto& [path, what] : taken) {
            if (!path.empty() && same_path(o.summary_json, path)) {
                spdlog::error("{}: --summary-json is {} ({}); choose another file for the summary", o.summary_json,
                              what, path);
                return kExitBadInput;
            }
        }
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
        // Only a regular file the summary made: never a device such as /dev/stdout, nor a link.
        if (fs::is_regular_file(fs::symlink_status(o.summary_json, ec))) fs::remove(o.summary_json, ec);
    };
    const std::size_t particles = setup->scene.particles.size();  // for a message after the setup moved
    std::optional<run::Run> runner;
    try {
        runner.emplace(std::move(*setup));
    } catch (const InputError& e) {
        discard_summary();
        spdlog::error("{}", e.what());
        return kExitBadInput;
    } catch (const std::bad_alloc&) {
        discard_summary();
        spdlog::error(
            "out of memory while starting the engine ({} particles); use fewer particles or a machine "
            "with more memory",
            particles);
        return kExitRuntimeError;
    } catch (const std::exception& e) {
        discard_summary();
        spdlog::error("{}", e.what());
        return kExitRuntimeError;
    }

    if (!o.quiet) {
        fmt::print("{}\n", run::start_line(runner->scene(), runner->plan()));
        if (!runner->plan().monitors_output.empty())
            fmt::print("Monitors: {} columns, a row per saved frame in {}\n", runner->setup().monitors->names().size(),
                       runner->plan().monitors_output);
        std::fflush(stdout);
    }

    const ProgressMode mode = o.quiet ? ProgressMode::None : progress_mode_from(o.progress, stderr);
    ProgressReporter progress(mode, stderr, runner->first_step(), runner->plan().last_step);
    run::RunCallbacks callbacks;
    if (progress.enabled()) {
        callbacks.progress_interval = progress.interval();
        callbacks.on_progress = [&progress](const run::Progress& p, bool final) {
            if (final)
                progress.finish(p);
            else
                progress.show(p);
        };
    }
    callbacks.on_warning = [](const std::string& w) { spdlog::warn("{}", w); };
    run::RunControl control;
    install_stop_handlers(control);
    run::RunSummary summary;
    try {
        summary = runner->execute(control, callbacks);
        remove_stop_handlers();
    } catch (const run::RunFailure& e) {
        // The frames already written are complete on disk (the writer flushes each one); the run
        // closed the file.
        remove_stop_handlers();
        discard_summary();
        progress.interrupt_line();
        spdlog::error("{}", e.what());
        const run::RunFailure::Outcome& out = e.outcome();
        if (out.last_good_state)
            spdlog::error("saved the last good state, t = {:g} s (step {}), as the last frame",
                          out.last_good_state->time, out.last_good_state->step);
        else if (!out.recovery_error.empty())
            spdlog::error("could not recompute the last good state: {}", out.recovery_error);
        if (!out.close_error.empty()) spdlog::error("{}: closing the results file failed: {}", output, out.close_error);
        const auto frames = out.frames_written;
        spdlog::error("the results file {} holds the {} frame{} saved before the error", output, frames,
                      frames == 1 ? "" : "s");
        return kExitRuntimeError;
    }

    if (!summary.completed)
        spdlog::warn("interrupted by {} at t = {:g} s (step {} of {}); saved the state and closed {}",
                     signal_name(stop_signal()), summary.simulated_time, summary.final_step, runner->plan().last_step,
                     output);

    if (!o.quiet) fmt::print("{}", run::summary_text(summary));
    if (json_file.is_open()) {
        json_file << run::summary_json(summary);
        json_file.close();
        if (!json_file) {
            spdlog::error("{}: writing the summary failed", o.summary_json);
            return kExitRuntimeError;
        }
    }
    return summary.completed ? kExitOk : kExitInterrupted;
}

}  // namespace

void add_run_command(CLI::App& app, CommandAction& action) {
    auto o = std::make_shared<RunOptions>();
    CLI::App* cmd = app.add_subcommand("run", "Run a scene file and write the results (HDF5)");
    cmd->add_option("SCENE", o->scene, "Scene file (YAML); not with --resume");
    cmd->add_option("--resume", o->resume,
                    "Continue the run saved in this results file from its last frame, bit for bit as if it had "
                    "not stopped; writes a new file (default: FILE's stem + _resumed.h5, next to FILE)")
        ->type_name("FILE");
    cmd->add_option("--until", o->until, "Stop at this time (s) instead of the scene's end time")
        ->type_name("T")
        ->check(finite_number("a time in s", true));
    cmd->add_option(
           "-o,--output", o->output,
           "Results file; a regular file there is replaced, a symlink written through, missing directories made; "
           "refused while another run writes it. Default: SCENE's stem + .h5 in the current directory")
        ->type_name("FILE");
    cmd->add_option("-t,--threads", o->threads, "OpenMP threads; 0 = OpenMP's default (OMP_NUM_THREADS or all cores)")
        ->type_name("N")
        ->check(whole_number(0, kMaxThreads))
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
        ->transform(size_value());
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

#include "kiesel/run/run_setup.hpp"

#include <filesystem>
#include <system_error>
#include <utility>

#include <fmt/format.h>

#include "kiesel/core/limits.hpp"
#include "kiesel/io/results/results_tools.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "kiesel/io/scene/scene_writer.hpp"
#include "kiesel/run/disk_check.hpp"
#include "kiesel/run/memory_check.hpp"
#include "kiesel/run/monitor_log.hpp"
#include "kiesel/run/results_contents.hpp"
#include "kiesel/sim/initial_checks.hpp"
#include "kiesel/sim/scene_checks.hpp"

namespace kiesel::run {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

bool same_file(const std::string& a, const std::string& b) {
    std::error_code ec;
    return fs::equivalent(a, b, ec) && !ec;
}

std::string stem(const std::string& path) { return fs::path(path).stem().string(); }

// Checks and plans a scene that has been read. `input` is the file read (or the in-memory scene's
// source file), `label` the name its initial-state errors carry.
RunSetup checked(Scene scene, std::optional<ResumePoint> resume, std::string input, const std::string& label,
                 const std::string& default_output, const RunOptions& options, Clock::time_point started) {
    RunSetup s;
    s.started = started;
    s.options = options;
    s.input = std::move(input);
    for (const std::string& w : sim::scene_warnings(scene)) s.warnings.push_back(w);
    if (const std::string m = memory_shortage(scene, options.device.empty() ? scene.device : options.device);
        !m.empty())
        throw SetupError(SetupProblem::Memory, InputError(label, 0, "", m), {}, std::move(s.warnings));
    if (!resume) {  // a resumed state is the run's own, not an initial one
        const sim::InitialCheck check = sim::check_initial_state(scene, options.threads);
        for (const std::string& w : check.warnings) s.warnings.push_back(w);
        if (!check.errors.empty()) {
            std::vector<std::string> errors;
            for (const std::string& e : check.errors) errors.push_back(InputError(label, 0, "", e).what());
            throw SetupError(SetupProblem::InitialState, InputError(label, 0, "", check.errors.front()),
                             std::move(errors), std::move(s.warnings));
        }
    }
    if (options.until >= 0) scene.end_time = options.until;
    // The monitors are checked against the scene now, before anything is written (their errors
    // name the scene file's lines).
    if (!scene.monitors.empty()) {
        try {
            s.monitors = std::make_shared<const analysis::MonitorSet>(scene, results_contents_for(scene).temperature);
        } catch (const InputError& e) {
            throw SetupError(SetupProblem::Input, e, {}, std::move(s.warnings));
        }
    }

    std::string output = options.output.empty() ? default_output : options.output;
    if (output.empty())
        throw SetupError(SetupProblem::Input, InputError(label, 0, "", "the run needs an output file"), {},
                         std::move(s.warnings));
    try {
        s.plan = make_run_plan(scene, options.threads, options.device.empty() ? scene.device : options.device,
                               std::move(output), resume ? resume->frame.step : 0,
                               options.until >= 0 ? EndTimeSource::Until : EndTimeSource::Scene);
    } catch (const InputError& e) {
        throw SetupError(SetupProblem::Input, InputError(label, 0, e.field(), e.why()), {}, std::move(s.warnings));
    }
    if (s.monitors) s.plan.monitors_output = monitors_path_for(s.plan.output);
    if (resume && s.plan.last_step <= resume->frame.step)
        throw SetupError(
            SetupProblem::AlreadyDone,
            InputError(s.input, 0, "",
                       fmt::format("the run already reached t = {:g} s; give a later --until", resume->frame.time)),
            {}, std::move(s.warnings));
    if (!s.input.empty() && same_file(s.plan.output, s.input))
        throw SetupError(SetupProblem::OutputIsInput,
                         InputError(s.plan.output, 0, "", "the output file is the input file; choose another with -o"),
                         {}, std::move(s.warnings));
    if (const std::string full = disk_space_shortage(scene, s.plan.expected_frames(), s.plan.output); !full.empty())
        throw SetupError(SetupProblem::DiskSpace, InputError(s.plan.output, 0, "", full), {}, std::move(s.warnings));
    s.scene = std::move(scene);
    s.resume = std::move(resume);
    return s;
}

}  // namespace

SetupError::SetupError(SetupProblem problem, const InputError& first, std::vector<std::string> errors,
                       std::vector<std::string> warnings)
    : InputError(first),
      problem_(problem),
      errors_(errors.empty() ? std::vector<std::string>{first.what()} : std::move(errors)),
      warnings_(std::move(warnings)) {}

RunSetup setup_run(const std::string& scene_file, const RunOptions& options) {
    const Clock::time_point started = Clock::now();
    Scene scene;
    try {
        scene = io::read_scene(scene_file);
    } catch (const InputError& e) {
        throw SetupError(SetupProblem::Input, e, {}, {});
    }
    return checked(std::move(scene), std::nullopt, scene_file, scene_file, stem(scene_file) + ".h5", options, started);
}

RunSetup setup_run(Scene scene, const RunOptions& options) {
    const Clock::time_point started = Clock::now();
    const std::string source = scene.source_file;
    // A scene built or changed in code has no text of its own: store the text the scene writer
    // gives it, which reads back to this scene, so that `kiesel run --resume` can re-read it. That
    // text names no library (it holds their materials itself), so the run stores none.
    std::string stored_text_problem;
    if (scene.source_text.empty()) {
        try {
            std::string text = io::write_scene_yaml(scene, {{}, {"written by the scene writer for this run"}});
            if (text.size() <= kMaxStoredTextBytes) {
                scene.source_text = std::move(text);
                scene.libraries.clear();
            } else {
                stored_text_problem = fmt::format("its text would be {} MiB, more than a results file stores ({} MiB)",
                                                  text.size() >> 20, kMaxStoredTextBytes >> 20);
            }
        } catch (const std::exception& e) {
            stored_text_problem = e.what();
        }
    }
    if (!stored_text_problem.empty())
        scene.warnings.push_back("the scene cannot be written as YAML (" + stored_text_problem +
                                 "): the results file holds no scene text, and the run cannot be resumed");
    return checked(std::move(scene), std::nullopt, source, source, source.empty() ? "" : stem(source) + ".h5", options,
                   started);
}

RunSetup setup_resume(const std::string& results_file, const RunOptions& options) {
    const Clock::time_point started = Clock::now();
    std::optional<ResumePoint> resume;
    try {
        resume = load_resume_point(results_file);
    } catch (const InputError& e) {
        throw SetupError(SetupProblem::Input, e, {}, {});
    }
    Scene scene = resume->scene;
    // Next to the file resumed, as `kiesel file cut` and `thin` write theirs.
    return checked(std::move(scene), std::move(resume), results_file, results_file,
                   io::derived_output_path(results_file, "_resumed.h5"), options, started);
}

}  // namespace kiesel::run

// Run, RunControl, Progress: a run through the run library (kiesel/run/run.hpp), as `kiesel run`
// does it, so the results file is the CLI's. The GIL is released while the run steps and taken
// again for each callback; a callback stops the run by returning False or raising kiesel.StopRun,
// any other exception stops it too and is raised again once the file is closed. Ctrl-C (Python's
// KeyboardInterrupt) is looked for at every progress report and stops the run the same way.
#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "bindings.hpp"
#include "kiesel/run/run.hpp"
#include "scene_holder.hpp"

namespace kiesel::python {

namespace {

// A run set up and not yet executed: run::Run is made in execute(), in the thread that runs it
// (docs/run-library.md: construct and execute a Run in the same thread).
struct RunJob {
    // What the setup says, kept for after the setup moved into the run (declared first: made first).
    run::RunPlan plan;
    std::vector<std::string> warnings;
    std::string input;
    std::vector<std::string> monitor_columns;  // the monitors' table's header ("name [unit]"), empty without
    std::optional<run::RunSetup> setup;        // until executed
    bool executed = false;

    explicit RunJob(run::RunSetup s) : plan(s.plan), warnings(s.warnings), input(s.input) {
        if (s.monitors)
            for (std::size_t c = 0; c < s.monitors->names().size(); ++c)
                monitor_columns.push_back(s.monitors->names()[c] +
                                          (s.monitors->units()[c].empty() ? "" : " [" + s.monitors->units()[c] + "]"));
        setup.emplace(std::move(s));
    }
};

struct ProgressReport {
    run::Progress p;
    bool final = false;
    std::shared_ptr<const std::vector<std::string>> monitor_columns;  // the names of p.monitors

    double fraction() const {
        const double steps = static_cast<double>(p.last_step - p.first_step);
        return steps > 0 ? static_cast<double>(p.step - p.first_step) / steps : 1.0;
    }
};

run::RunOptions options(const std::optional<std::filesystem::path>& output, int threads,
                        const std::optional<std::string>& device, std::optional<double> until,
                        std::size_t device_memory_limit) {
    run::RunOptions o;
    o.output = output ? output->string() : std::string();
    o.threads = threads;
    o.device = device.value_or("");
    o.until = until.value_or(-1);
    o.device_memory_limit = device_memory_limit;
    if (threads < 0) throw py::value_error("threads must be >= 0 (0: OpenMP's default)");
    return o;
}

}  // namespace

void bind_run(py::module_& m) {
    // Made once and never freed (a static py::object would be released after the interpreter).
    static const py::handle stop_run = py::handle(
        PyErr_NewExceptionWithDoc("kiesel.StopRun",
                                  "Raise it in a progress or frame callback to stop the run (the state of the last "
                                  "completed step is saved and the file closed).",
                                  nullptr, nullptr));
    m.attr("StopRun") = stop_run;

    py::class_<run::RunControl, std::shared_ptr<run::RunControl>>(
        m, "RunControl", "Steers a run from another thread: stop(), pause(), resume(). Every method is thread-safe.")
        .def(py::init<>())
        .def("stop", &run::RunControl::request_stop,
             "The run stops before its next step, saves that state and closes the file (completed False).")
        .def("pause", &run::RunControl::pause, "The run waits between two steps (results stay bit for bit the same).")
        .def("resume", &run::RunControl::resume)
        .def_property_readonly("stop_requested", &run::RunControl::stop_requested)
        .def_property_readonly("pause_requested", &run::RunControl::pause_requested);

    py::class_<ProgressReport>(m, "Progress", "What a progress callback is given.")
        .def_property_readonly(
            "time", [](const ProgressReport& r) { return r.p.time; }, "s, simulated")
        .def_property_readonly(
            "end_time", [](const ProgressReport& r) { return r.p.end_time; }, "s")
        .def_property_readonly("step", [](const ProgressReport& r) { return r.p.step; })
        .def_property_readonly("first_step", [](const ProgressReport& r) { return r.p.first_step; })
        .def_property_readonly("last_step", [](const ProgressReport& r) { return r.p.last_step; })
        .def_property_readonly("fraction", &ProgressReport::fraction, "of this run's steps done, 0 ... 1")
        .def_property_readonly(
            "loop_seconds", [](const ProgressReport& r) { return r.p.loop_seconds; },
            "wall time since the time loop started")
        .def_property_readonly(
            "eta_seconds",
            [](const ProgressReport& r) -> std::optional<double> {
                const double f = r.fraction();
                if (!(f > 0)) return std::nullopt;
                return r.p.loop_seconds * (1 - f) / f;
            },
            "wall time left at the rate so far (None before the first step)")
        .def_readonly("final", &ProgressReport::final, "the last report, when the time loop has ended")
        .def_property_readonly("contacts_pp", [](const ProgressReport& r) { return r.p.stats.contacts_pp; })
        .def_property_readonly("contacts_pw", [](const ProgressReport& r) { return r.p.stats.contacts_pw; })
        .def_property_readonly("active_particles", [](const ProgressReport& r) { return r.p.stats.active_particles; })
        .def_property_readonly("lost_particles", [](const ProgressReport& r) { return r.p.stats.lost_particles; })
        .def_property_readonly("verlet_rebuilds", [](const ProgressReport& r) { return r.p.stats.verlet_rebuilds; })
        .def_property_readonly("broken_bonds", [](const ProgressReport& r) { return r.p.stats.broken_bonds; })
        .def_property_readonly(
            "monitors",
            [](const ProgressReport& r) {
                py::dict out;
                for (std::size_t c = 0; c < r.p.monitors.size() && c < r.monitor_columns->size(); ++c)
                    out[py::str((*r.monitor_columns)[c])] = r.p.monitors[c];
                return out;
            },
            "The scene's monitors at the latest saved frame, by column ('time [s]' first; Run.monitor_columns); "
            "empty without monitors and before the first")
        .def_property_readonly(
            "skin", [](const ProgressReport& r) { return r.p.stats.skin; }, "m")
        .def("__repr__", [](const ProgressReport& r) {
            return "<kiesel.Progress step " + std::to_string(r.p.step) + " of " + std::to_string(r.p.last_step) + ">";
        });

    py::class_<RunJob, std::shared_ptr<RunJob>>(m, "Run",
                                                "A run set up (read, checked and planned; nothing written yet). "
                                                "execute() creates the results file and runs it.")
        .def(py::init([](const py::object& scene, std::optional<std::filesystem::path> output, int threads,
                         std::optional<std::string> device, std::optional<double> until, std::size_t memory) {
                 const run::RunOptions o = options(output, threads, device, until, memory);
                 if (py::isinstance<SceneHolder>(scene))
                     return std::make_shared<RunJob>(run::setup_run(scene.cast<const SceneHolder&>().scene, o));
                 return std::make_shared<RunJob>(run::setup_run(scene.cast<std::filesystem::path>().string(), o));
             }),
             py::arg("scene"), py::kw_only(), py::arg("output") = py::none(), py::arg("threads") = 0,
             py::arg("device") = py::none(), py::arg("until") = py::none(), py::arg("device_memory_limit") = 0,
             "Sets up a run of a Scene or a scene file (kiesel.SetupError when it cannot start). output: the "
             "results file (default: the scene's stem + .h5 here); threads: OpenMP threads (0: OpenMP's default, "
             "a maximum: the engine may use fewer, KIESEL_THREAD_TUNING=0 keeps it); device: cpu, gpu, "
             "device-host (default: the scene's); until: end time (s) instead of the scene's.")
        .def_static(
            "resume",
            [](const std::filesystem::path& results, std::optional<std::filesystem::path> output, int threads,
               std::optional<std::string> device, std::optional<double> until, std::size_t memory) {
                return std::make_shared<RunJob>(
                    run::setup_resume(results.string(), options(output, threads, device, until, memory)));
            },
            py::arg("results"), py::kw_only(), py::arg("output") = py::none(), py::arg("threads") = 0,
            py::arg("device") = py::none(), py::arg("until") = py::none(), py::arg("device_memory_limit") = 0,
            "Continues the run saved in a results file (`kiesel run --resume`).")
        .def_property_readonly("warnings", [](const RunJob& j) { return j.warnings; })
        .def_property_readonly("input", [](const RunJob& j) { return j.input; })
        .def_property_readonly("output", [](const RunJob& j) { return j.plan.output; })
        .def_property_readonly(
            "monitors",
            [](const RunJob& j) -> py::object {
                if (j.plan.monitors_output.empty()) return py::none();
                return py::str(j.plan.monitors_output);
            },
            "The monitors' table (CSV, a row per saved frame: docs/analysis.md), None when the scene has no monitors")
        .def_property_readonly(
            "monitor_columns", [](const RunJob& j) { return j.monitor_columns; },
            "The monitors' table's header: 'time [s]' then each monitor's columns")
        .def_property_readonly("first_step", [](const RunJob& j) { return j.plan.first_step; })
        .def_property_readonly("last_step", [](const RunJob& j) { return j.plan.last_step; })
        .def_property_readonly("save_every", [](const RunJob& j) { return j.plan.save_every; })
        .def_property_readonly("expected_frames", [](const RunJob& j) { return j.plan.expected_frames(); })
        .def_property_readonly("threads", [](const RunJob& j) { return j.plan.threads; })
        .def_property_readonly("device", [](const RunJob& j) { return j.plan.device; })
        .def_property_readonly("executed", [](const RunJob& j) { return j.executed; })
        .def_property_readonly("start_line",
                               [](const RunJob& j) {
                                   if (!j.setup) throw std::logic_error("the run was executed");
                                   return run::start_line(j.setup->scene, j.plan);
                               })
        .def(
            "execute",
            [](RunJob& job, const py::object& progress, const py::object& on_frame, const py::object& on_warning,
               std::shared_ptr<run::RunControl> control, double interval) {
                if (job.executed || !job.setup) throw std::logic_error("a Run executes once; set up another");
                if (!(interval >= 0)) throw py::value_error("progress_interval must be >= 0 s");
                job.executed = true;
                if (!control) control = std::make_shared<run::RunControl>();
                // A Python exception raised in a callback: the run stops, and it is raised once the file is closed.
                std::optional<py::error_already_set> pending;
                const auto call = [&](const py::object& f, auto&&... args) {
                    if (pending || f.is_none()) return;
                    try {
                        const py::object r = f(std::forward<decltype(args)>(args)...);
                        if (r.ptr() == Py_False) control->request_stop();
                    } catch (py::error_already_set& e) {
                        if (!e.matches(stop_run)) pending.emplace(std::move(e));
                        control->request_stop();
                    }
                };
                const auto monitor_columns = std::make_shared<const std::vector<std::string>>(job.monitor_columns);
                run::RunCallbacks callbacks;
                callbacks.progress_interval = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                    std::chrono::duration<double>(interval));
                callbacks.on_progress = [&](const run::Progress& p, bool final) {
                    py::gil_scoped_acquire gil;
                    if (!pending && PyErr_CheckSignals() != 0) {  // Ctrl-C while the run stepped
                        pending.emplace();
                        control->request_stop();
                        return;
                    }
                    call(progress, ProgressReport{p, final, monitor_columns});
                };
                if (!on_frame.is_none())
                    callbacks.on_frame = [&](const Frame& f) {
                        py::gil_scoped_acquire gil;
                        call(on_frame, std::make_shared<Frame>(f));  // a copy: f lives only during the call
                    };
                const py::object warn = py::module_::import("warnings").attr("warn");
                const py::object runtime_warning = py::module_::import("builtins").attr("RuntimeWarning");
                callbacks.on_warning = [&](const std::string& w) {
                    py::gil_scoped_acquire gil;
                    if (on_warning.is_none())
                        call(warn, w, runtime_warning);
                    else
                        call(on_warning, w);
                };
                run::RunSummary summary;
                {
                    py::gil_scoped_release release;
                    run::Run r(std::move(*job.setup));
                    job.setup.reset();
                    summary = r.execute(*control, callbacks);
                }
                if (pending) throw std::move(*pending);
                py::dict out = py::module_::import("json").attr("loads")(run::summary_json(summary));
                out["text"] = run::summary_text(summary);
                return py::module_::import("kiesel._running").attr("RunSummary")(out);
            },
            py::kw_only(), py::arg("progress") = py::none(), py::arg("on_frame") = py::none(),
            py::arg("on_warning") = py::none(), py::arg("control") = nullptr, py::arg("progress_interval") = 0.2,
            "Creates the results file and runs to the end or a stop; returns a kiesel.RunSummary (summary_json's keys "
            "and "
            "'text'). progress(Progress) at most every progress_interval s and once at the end; on_frame(Frame) for "
            "every saved frame; either stops the run by returning False or raising kiesel.StopRun.");
}

}  // namespace kiesel::python

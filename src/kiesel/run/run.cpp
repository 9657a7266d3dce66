#include "kiesel/run/run.hpp"

#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <fmt/format.h>

#include "kiesel/core/error.hpp"
#include "kiesel/io/results/results_writer.hpp"
#include "kiesel/run/async_writer.hpp"
#include "kiesel/run/monitor_log.hpp"
#include "kiesel/run/results_contents.hpp"

namespace kiesel::run {

namespace {

// Which stop criterion of the scene (simulation.stop_when) the state after a step meets, as the
// summary says it; "" for none. Checked after every step, so the run ends on the first step that
// meets one.
std::string stop_criterion_met(const Scene& scene, const sim::StepStats& stats) {
    const StopCriteria& c = scene.stop;
    if (c.broken_bonds > 0 && stats.broken_bonds >= c.broken_bonds)
        return fmt::format("{} {} broken (stop_when.broken_bonds: {})", stats.broken_bonds,
                           stats.broken_bonds == 1 ? "bond" : "bonds", c.broken_bonds);
    if (c.broken_bond_fraction > 0 &&
        static_cast<double>(stats.broken_bonds) >= c.broken_bond_fraction * static_cast<double>(scene.bonds.size()))
        return fmt::format("{} of {} bonds broken (stop_when.broken_bond_fraction: {:g})", stats.broken_bonds,
                           scene.bonds.size(), c.broken_bond_fraction);
    return "";
}

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

sim::SimulatorOptions simulator_options(const RunOptions& o, const std::string& device) {
    sim::SimulatorOptions options{o.threads, sim::parse_backend(device)};
    options.device_memory_limit = o.device_memory_limit;
    return options;
}

// A file the writer created but that holds no frame is of no use and would look like a result.
// (The writer removes the file it wrote: a symbolic link's target, not the link.)
void remove_empty_results(io::ResultsWriter& writer) { writer.discard(); }

}  // namespace

struct Run::Impl {
    RunSetup setup;
    std::optional<io::ResultsWriter> writer;
    std::optional<MonitorLog> monitor_log;  // the scene's monitors, a row per saved frame
    std::string monitor_warning;            // said once execute() runs
    std::unique_ptr<sim::Simulator> sim;

    // The simulators read setup.scene, which lives as long as they do (the members go in reverse
    // order, and a moved Run moves only the pointer to this Impl): shared, not copied.
    sim::SharedScene scene() const { return {sim::SharedScene{}, &setup.scene}; }
    bool executed = false;
    bool skin_cap_warned = false;

    Progress progress(std::uint64_t first_step, Clock::time_point loop_start) const {
        Progress p{sim->time(),          setup.scene.end_time,      sim->step_count(), first_step,
                   setup.plan.last_step, seconds_since(loop_start), sim->stats(),      {}};
        if (monitor_log) p.monitors = monitor_log->latest();
        return p;
    }

    // Says once that the device memory limit holds the skin down (a slower run, same results).
    void warn_if_skin_capped(const RunCallbacks& callbacks) {
        if (skin_cap_warned) return;
        const double cap = sim->stats().skin_memory_cap;
        if (cap <= 0) return;
        skin_cap_warned = true;
        if (callbacks.on_warning)
            callbacks.on_warning(fmt::format(
                "device memory limit: the Verlet skin is held at or below {:.4g} m at t = {:.6g} s, since the lists "
                "of a larger one would not fit (results do not change; steps may be slower)",
                cap, sim->time()));
    }

    // After a blow-up in the step after `failed_at`, the state just before it is recomputed exactly
    // from the last saved frame (a restart is bitwise faithful) and saved, so the file ends on the
    // last good state.
    std::optional<LastGoodState> save_last_good_state(const Frame& last_saved, std::uint64_t failed_at,
                                                      const RunCallbacks& callbacks, std::string& error) {
        if (!last_saved.history.valid || failed_at <= last_saved.step) return std::nullopt;
        try {
            sim::Simulator replay(scene(), simulator_options(setup.options, setup.plan.device), last_saved);
            while (replay.step_count() < failed_at) replay.step();
            const Frame good = replay.take_frame();
            writer->write_frame(good);
            if (monitor_log) monitor_log->append(good);
            const LastGoodState saved{replay.time(), replay.step_count()};
            if (callbacks.on_frame) callbacks.on_frame(good);
            return saved;
        } catch (const std::exception& e) {
            error = e.what();
            return std::nullopt;
        }
    }
};

Run::Run(RunSetup setup) : impl_(std::make_unique<Impl>()) {
    impl_->setup = std::move(setup);
    const RunSetup& s = impl_->setup;
    // The results file is at its path before the engine is built, so that path errors come first.
    impl_->writer.emplace(s.plan.output, s.scene, results_contents_for(s.scene));
    try {
        if (s.monitors) {
            std::optional<MonitorLogResume> from;
            if (s.resume) from = MonitorLogResume{monitors_path_for(s.input), s.resume->frame.time};
            impl_->monitor_log.emplace(s.plan.monitors_output, s.monitors, from, impl_->monitor_warning);
        }
        const sim::SimulatorOptions options = simulator_options(s.options, s.plan.device);
        impl_->sim = s.resume ? std::make_unique<sim::Simulator>(impl_->scene(), options, s.resume->frame)
                              : std::make_unique<sim::Simulator>(impl_->scene(), options);
    } catch (...) {
        if (impl_->monitor_log) impl_->monitor_log->discard();
        remove_empty_results(*impl_->writer);
        throw;
    }
}

Run::~Run() = default;
Run::Run(Run&&) noexcept = default;
Run& Run::operator=(Run&&) noexcept = default;

const Scene& Run::scene() const { return impl_->setup.scene; }
const RunPlan& Run::plan() const { return impl_->setup.plan; }
const RunSetup& Run::setup() const { return impl_->setup; }
std::uint64_t Run::first_step() const { return impl_->setup.resume ? impl_->setup.resume->frame.step : 0; }

RunSummary Run::execute(RunControl& control, const RunCallbacks& callbacks) {
    Impl& r = *impl_;
    if (r.executed) throw std::logic_error("Run::execute: a Run runs once");
    r.executed = true;
    sim::Simulator& sim = *r.sim;
    io::ResultsWriter& writer = *r.writer;
    const RunPlan& plan = r.setup.plan;
    const std::uint64_t first_step = sim.step_count();

    bool interrupted = false;
    std::string stop_reason;  // a stop criterion met (simulation.stop_when)
    double loop_seconds = 0;
    Frame last_frame;  // the last saved state, to recover the last good one after a blow-up
    try {
        // Compression and I/O on a writer thread, overlapping the steps; unwinding an error out of
        // this block first writes what is queued and joins the thread (async_writer.hpp).
        // The monitors' row of each frame is computed on the writer thread, after the frame is
        // written: it delays the engine only where the writer falls two frames behind.
        std::function<void(const Frame&)> monitor_row;
        if (r.monitor_log) monitor_row = [&log = *r.monitor_log](const Frame& f) { log.append(f); };
        if (!r.monitor_warning.empty() && callbacks.on_warning) callbacks.on_warning(r.monitor_warning);
        AsyncWriter saver(writer, 2, std::move(monitor_row));
        last_frame = sim.take_frame();
        saver.write(last_frame);  // t = 0, or the state resumed from
        if (callbacks.on_frame) callbacks.on_frame(last_frame);
        std::uint64_t last_saved = sim.step_count();
        const Clock::time_point loop_start = Clock::now();
        std::optional<ProgressTimer> timer;
        if (callbacks.on_progress) timer.emplace(callbacks.progress_interval, first_step);
        while (sim.step_count() < plan.last_step) {
            // Checked before each step: a stop always ends on a completed step.
            if (control.stop_requested()) {
                interrupted = true;
                break;
            }
            if (control.pause_requested()) {
                if (callbacks.on_pause) callbacks.on_pause(r.progress(first_step, loop_start));
                control.wait_while_paused();
                continue;  // the stop check comes first again
            }
            sim.step();
            const std::uint64_t k = sim.step_count();
            if (stop_reason.empty()) stop_reason = stop_criterion_met(r.setup.scene, sim.stats());
            if (!stop_reason.empty()) break;
            if (k % plan.save_every == 0 || k == plan.last_step) {
                last_frame = sim.take_frame();
                saver.write(last_frame);
                last_saved = k;
                r.warn_if_skin_capped(callbacks);
                if (callbacks.on_frame) callbacks.on_frame(last_frame);
            }
            if (timer && timer->due(k)) callbacks.on_progress(r.progress(first_step, loop_start), false);
        }
        loop_seconds = seconds_since(loop_start);
        if (callbacks.on_progress) callbacks.on_progress(r.progress(first_step, loop_start), true);
        if ((interrupted || !stop_reason.empty()) && last_saved != sim.step_count()) {
            last_frame = sim.take_frame();
            saver.write(last_frame);
            if (callbacks.on_frame) callbacks.on_frame(last_frame);
        }
        saver.finish();
        writer.close();
    } catch (const std::exception& e) {
        // SimulationError (the state blew up) or a failed write: the frames already written are
        // complete on disk (the writer flushes each one), so close and keep the file.
        const bool memory = dynamic_cast<const DeviceMemoryError*>(&e) != nullptr;
        const bool blow_up = dynamic_cast<const SimulationError*>(&e) != nullptr && !memory;
        RunFailure::Outcome outcome;
        outcome.output = plan.output;
        // A blow-up: recompute and save the last good state. Not for a memory error: the state is
        // sound, and the same lists would not fit again.
        if (blow_up)
            outcome.last_good_state =
                r.save_last_good_state(last_frame, sim.step_count(), callbacks, outcome.recovery_error);
        try {
            writer.close();
        } catch (const std::exception& close_error) {
            outcome.close_error = close_error.what();
        }
        outcome.frames_written = writer.frames_written();
        throw RunFailure(e.what(),
                         blow_up  ? RunFailure::Cause::BlowUp
                         : memory ? RunFailure::Cause::DeviceMemory
                                  : RunFailure::Cause::Other,
                         std::move(outcome));
    }

    const sim::StepStats stats = sim.stats();
    RunSummary summary;
    summary.completed = !interrupted;
    summary.stop_reason = stop_reason;
    summary.particles = r.setup.scene.particles.size();
    summary.first_step = first_step;
    summary.final_step = sim.step_count();
    summary.steps = summary.final_step - first_step;  // this run's, not from t = 0 after a resume
    summary.simulated_time = sim.time();
    summary.frames = writer.frames_written();
    summary.loop_seconds = loop_seconds;
    summary.contacts_pp = stats.contacts_pp;
    summary.contacts_pw = stats.contacts_pw;
    summary.lost_particles = stats.lost_particles;
    summary.bonds = r.setup.scene.bonds.size();
    summary.broken_bonds = last_frame.broken_bond_count();  // the end state: the last step is always saved
    summary.verlet_rebuilds = stats.verlet_rebuilds;
    summary.skin = stats.skin;
    summary.skin_memory_cap = stats.skin_memory_cap;
    const sim::DeviceMemory memory = sim.device_memory();
    summary.device_memory_bytes = memory.current_bytes;
    summary.device_memory_peak_bytes = memory.peak_bytes;
    summary.threads = plan.threads;
    summary.device = plan.device;
    summary.output = plan.output;
    summary.monitors = plan.monitors_output;
    summary.wall_seconds = seconds_since(r.setup.started);
    return summary;
}

}  // namespace kiesel::run

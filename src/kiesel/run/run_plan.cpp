#include "kiesel/run/run_plan.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "kiesel/core/error.hpp"
#include "kiesel/sim/simulator.hpp"

namespace kiesel::run {

namespace {

const char* plural(std::size_t n, const char* one, const char* many) { return n == 1 ? one : many; }

}  // namespace

std::size_t RunPlan::expected_frames() const {
    // The first frame, the multiples of save_every after first_step up to last_step, and the last
    // step when it is not one of them.
    return 1 + static_cast<std::size_t>(last_step / save_every - first_step / save_every) +
           (last_step % save_every != 0 ? 1 : 0);
}

RunPlan make_run_plan(const Scene& scene, int requested_threads, std::string device, std::string output,
                      std::uint64_t first_step, EndTimeSource end) {
    const double dt = scene.time_step;
    const std::string& file = scene.source_file;
    const bool until = end == EndTimeSource::Until;
    const std::string end_field = until ? "--until" : "simulation.end_time";
    const std::string end_name = until ? "--until" : "end_time";
    if (!(dt > 0) || !std::isfinite(dt))
        throw InputError(file, 0, "simulation.time_step", fmt::format("must be a positive number, got {}", dt));
    // Checked before rounding: llround of a ratio beyond 2^63 gives LLONG_MIN, which became 0 steps.
    const double steps = scene.end_time / dt;
    if (!(steps < static_cast<double>(kMaxSteps)))
        throw InputError(
            file, 0, end_field,
            fmt::format("{} {:g} s is {} time steps of {:g} s (simulation.time_step), more than a run can count "
                        "(2^53 = {}); give a larger time_step or a shorter {}",
                        end_name, scene.end_time, std::isfinite(steps) ? fmt::format("{:.3g}", steps) : "over 1e308",
                        dt, kMaxSteps, end_name));
    if (!(steps >= 0.5))  // llround would give 0 steps
        throw InputError(file, 0, end_field,
                         fmt::format("{} {:g} s is less than one time step {:g} s: the run would do nothing", end_name,
                                     scene.end_time, dt));
    RunPlan plan;
    plan.first_step = first_step;
    plan.last_step = static_cast<std::uint64_t>(std::llround(steps));
    // A save interval that reaches the end (1e14 s, "only at the end"): the first and the last frame.
    const double save = scene.save_interval / dt;
    plan.save_every = save < static_cast<double>(plan.last_step)
                          ? static_cast<std::uint64_t>(std::max(1LL, std::llround(save)))
                          : plan.last_step;
    plan.threads = sim::effective_threads(scene.particles.size(), requested_threads);
    plan.device = std::move(device);
    plan.output = std::move(output);
    return plan;
}

std::string start_line(const Scene& scene, const RunPlan& plan) {
    std::size_t triangles = 0;
    for (const WallSpec& w : scene.walls) triangles += w.mesh.triangles.size();
    const std::string steps = plan.first_step == 0 ? fmt::format("{} steps", plan.last_step)
                                                   : fmt::format("{} steps, from step {} to {}", plan.steps(),
                                                                 plan.first_step, plan.last_step);
    const std::size_t frames = plan.expected_frames();
    return fmt::format(
        "Running {}: {} {}, {} {} ({} triangles), {} {}; dt {:g} s, end time {:g} s ({}), save interval {:g} s "
        "(every {} steps, {} {}); device {}, {} {}; output {}",
        scene.source_file.empty() ? "<scene>" : scene.source_file, scene.particles.size(),
        plural(scene.particles.size(), "particle", "particles"), scene.walls.size(),
        plural(scene.walls.size(), "wall", "walls"), triangles, scene.materials.size(),
        plural(scene.materials.size(), "material", "materials"), scene.time_step, scene.end_time, steps,
        scene.save_interval, plan.save_every, frames, plural(frames, "frame", "frames"), plan.device, plan.threads,
        plural(static_cast<std::size_t>(plan.threads), "thread", "threads"), plan.output);
}

}  // namespace kiesel::run

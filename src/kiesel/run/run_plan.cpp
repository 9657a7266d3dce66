#include "kiesel/run/run_plan.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "kiesel/sim/simulator.hpp"

namespace kiesel::run {

namespace {

const char* plural(std::size_t n, const char* one, const char* many) { return n == 1 ? one : many; }

}  // namespace

std::size_t RunPlan::expected_frames() const {
    return 1 + static_cast<std::size_t>(last_step / save_every) + (last_step % save_every != 0 ? 1 : 0);
}

RunPlan make_run_plan(const Scene& scene, int requested_threads, std::string device, std::string output) {
    RunPlan plan;
    const double dt = scene.time_step;
    plan.last_step = static_cast<std::uint64_t>(std::max(0LL, std::llround(scene.end_time / dt)));
    plan.save_every = static_cast<std::uint64_t>(std::max(1LL, std::llround(scene.save_interval / dt)));
    plan.threads = sim::effective_threads(scene.particles.size(), requested_threads);
    plan.device = std::move(device);
    plan.output = std::move(output);
    return plan;
}

std::string start_line(const Scene& scene, const RunPlan& plan) {
    std::size_t triangles = 0;
    for (const WallSpec& w : scene.walls) triangles += w.mesh.triangles.size();
    return fmt::format(
        "Running {}: {} {}, {} {} ({} triangles), {} {}; dt {:g} s, end time {:g} s ({} steps), save interval {:g} s "
        "(every {} steps, {} frames); device {}, {} {}; output {}",
        scene.source_file.empty() ? "<scene>" : scene.source_file, scene.particles.size(),
        plural(scene.particles.size(), "particle", "particles"), scene.walls.size(),
        plural(scene.walls.size(), "wall", "walls"), triangles, scene.materials.size(),
        plural(scene.materials.size(), "material", "materials"), scene.time_step, scene.end_time, plan.last_step,
        scene.save_interval, plan.save_every, plan.expected_frames(), plan.device, plan.threads,
        plural(static_cast<std::size_t>(plan.threads), "thread", "threads"), plan.output);
}

}  // namespace kiesel::run

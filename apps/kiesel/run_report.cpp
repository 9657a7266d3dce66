#include "run_report.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "kiesel/sim/simulator.hpp"
#include "progress.hpp"

namespace kiesel::cli {

namespace {

// JSON has no inf or nan.
std::string json_number(double x) { return std::isfinite(x) ? fmt::format("{}", x) : std::string("null"); }

// Minimal JSON string escaping: the only free text is a file path.
std::string json_string(const std::string& s) {
    std::string out = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
        } else {
            out += c;
        }
    }
    return out + "\"";
}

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

double RunSummary::particle_steps_per_second() const {
    if (!(loop_seconds > 0)) return 0;
    return static_cast<double>(particles) * static_cast<double>(steps) / loop_seconds;
}

std::string summary_text(const RunSummary& s) {
    std::string out =
        fmt::format("{}: {} steps (t = {:g} s), {} {} saved to {}\n", s.completed ? "Finished" : "Interrupted", s.steps,
                    s.simulated_time, s.frames, plural(s.frames, "frame", "frames"), s.output);
    const double steps_per_second = s.loop_seconds > 0 ? static_cast<double>(s.steps) / s.loop_seconds : 0;
    out += fmt::format("  wall time        {:.3f} s (time loop {:.3f} s){}\n", s.wall_seconds, s.loop_seconds,
                       s.wall_seconds >= 60 ? " = " + format_duration(s.wall_seconds) : std::string());
    out += fmt::format("  speed            {:.4g} particle-steps/s ({:.4g} steps/s, {} {})\n",
                       s.particle_steps_per_second(), steps_per_second, s.threads,
                       plural(static_cast<std::size_t>(s.threads), "thread", "threads"));
    out += fmt::format("  contacts at end  {} particle-particle, {} particle-wall\n", s.contacts_pp, s.contacts_pw);
    out += fmt::format("  lost particles   {}\n", s.lost_particles);
    out += fmt::format("  Verlet rebuilds  {}\n", s.verlet_rebuilds);
    out += fmt::format("  final skin       {:.4g} m{}\n", s.skin,
                       s.skin_memory_cap > 0
                           ? fmt::format(" (held at or below {:.4g} m by the device memory limit)", s.skin_memory_cap)
                           : std::string());
    if (s.device_memory_peak_bytes > 0)
        out += fmt::format("  device memory    {:.1f} MB at the end, {:.1f} MB at the peak ({:.0f} B per particle)\n",
                           s.device_memory_bytes / 1e6, s.device_memory_peak_bytes / 1e6,
                           s.particles ? static_cast<double>(s.device_memory_peak_bytes) / s.particles : 0.0);
    return out;
}

std::string summary_json(const RunSummary& s) {
    std::string out = "{\n";
    out += fmt::format("  \"completed\": {},\n", s.completed ? "true" : "false");
    out += fmt::format("  \"particles\": {},\n", s.particles);
    out += fmt::format("  \"steps\": {},\n", s.steps);
    out += fmt::format("  \"simulated_time_s\": {},\n", json_number(s.simulated_time));
    out += fmt::format("  \"frames\": {},\n", s.frames);
    out += fmt::format("  \"loop_seconds\": {},\n", json_number(s.loop_seconds));
    out += fmt::format("  \"wall_seconds\": {},\n", json_number(s.wall_seconds));
    out += fmt::format("  \"particle_steps_per_second\": {},\n", json_number(s.particle_steps_per_second()));
    out += fmt::format("  \"contacts_pp\": {},\n", s.contacts_pp);
    out += fmt::format("  \"contacts_pw\": {},\n", s.contacts_pw);
    out += fmt::format("  \"lost_particles\": {},\n", s.lost_particles);
    out += fmt::format("  \"verlet_rebuilds\": {},\n", s.verlet_rebuilds);
    out += fmt::format("  \"skin_m\": {},\n", json_number(s.skin));
    out += fmt::format("  \"skin_memory_cap_m\": {},\n", json_number(s.skin_memory_cap));
    out += fmt::format("  \"device_memory_bytes\": {},\n", s.device_memory_bytes);
    out += fmt::format("  \"device_memory_peak_bytes\": {},\n", s.device_memory_peak_bytes);
    out += fmt::format("  \"threads\": {},\n", s.threads);
    out += fmt::format("  \"device\": {},\n", json_string(s.device));
    out += fmt::format("  \"output\": {}\n", json_string(s.output));
    return out + "}\n";
}

}  // namespace kiesel::cli

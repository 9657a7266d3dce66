#include "kiesel/run/run_summary.hpp"

#include <cmath>

#include <fmt/format.h>

namespace kiesel::run {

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

std::string format_duration(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0) return "--";
    if (seconds < 10) return fmt::format("{:.1f} s", seconds);
    const auto total = static_cast<long long>(std::llround(seconds));
    if (total < 60) return fmt::format("{} s", total);
    if (total < 3600) return fmt::format("{} min {:02} s", total / 60, total % 60);
    return fmt::format("{} h {:02} min", total / 3600, (total % 3600) / 60);
}

double RunSummary::particle_steps_per_second() const {
    if (!(loop_seconds > 0)) return 0;
    return static_cast<double>(particles) * static_cast<double>(steps) / loop_seconds;
}

std::string summary_text(const RunSummary& s) {
    const std::string reached =
        s.first_step == 0 ? fmt::format("t = {:g} s", s.simulated_time)
                          : fmt::format("from step {} to {}, t = {:g} s", s.first_step, s.final_step, s.simulated_time);
    std::string out =
        fmt::format("{}: {} {} ({}), {} {} saved to {}\n", s.completed ? "Finished" : "Interrupted", s.steps,
                    plural(s.steps, "step", "steps"), reached, s.frames, plural(s.frames, "frame", "frames"), s.output);
    if (!s.stop_reason.empty()) out += fmt::format("  stopped early    {}\n", s.stop_reason);
    if (!s.monitors.empty()) out += fmt::format("  monitors         {}\n", s.monitors);
    const double steps_per_second = s.loop_seconds > 0 ? static_cast<double>(s.steps) / s.loop_seconds : 0;
    out += fmt::format("  wall time        {:.3f} s (time loop {:.3f} s){}\n", s.wall_seconds, s.loop_seconds,
                       s.wall_seconds >= 60 ? " = " + format_duration(s.wall_seconds) : std::string());
    out += fmt::format("  speed            {:.4g} particle-steps/s ({:.4g} steps/s, {} {})\n",
                       s.particle_steps_per_second(), steps_per_second, s.threads,
                       plural(static_cast<std::size_t>(s.threads), "thread", "threads"));
    out += fmt::format("  contacts at end  {} particle-particle, {} particle-wall\n", s.contacts_pp, s.contacts_pw);
    out += fmt::format("  lost particles   {}\n", s.lost_particles);
    if (s.bonds > 0) out += fmt::format("  bonds            {} of {} broken\n", s.broken_bonds, s.bonds);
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
    out += fmt::format("  \"stop_reason\": {},\n", json_string(s.stop_reason));
    out += fmt::format("  \"particles\": {},\n", s.particles);
    out += fmt::format("  \"steps\": {},\n", s.steps);
    out += fmt::format("  \"first_step\": {},\n", s.first_step);
    out += fmt::format("  \"final_step\": {},\n", s.final_step);
    out += fmt::format("  \"simulated_time_s\": {},\n", json_number(s.simulated_time));
    out += fmt::format("  \"frames\": {},\n", s.frames);
    out += fmt::format("  \"loop_seconds\": {},\n", json_number(s.loop_seconds));
    out += fmt::format("  \"wall_seconds\": {},\n", json_number(s.wall_seconds));
    out += fmt::format("  \"particle_steps_per_second\": {},\n", json_number(s.particle_steps_per_second()));
    out += fmt::format("  \"contacts_pp\": {},\n", s.contacts_pp);
    out += fmt::format("  \"contacts_pw\": {},\n", s.contacts_pw);
    out += fmt::format("  \"lost_particles\": {},\n", s.lost_particles);
    out += fmt::format("  \"bonds\": {},\n", s.bonds);
    out += fmt::format("  \"broken_bonds\": {},\n", s.broken_bonds);
    out += fmt::format("  \"verlet_rebuilds\": {},\n", s.verlet_rebuilds);
    out += fmt::format("  \"skin_m\": {},\n", json_number(s.skin));
    out += fmt::format("  \"skin_memory_cap_m\": {},\n", json_number(s.skin_memory_cap));
    out += fmt::format("  \"device_memory_bytes\": {},\n", s.device_memory_bytes);
    out += fmt::format("  \"device_memory_peak_bytes\": {},\n", s.device_memory_peak_bytes);
    out += fmt::format("  \"threads\": {},\n", s.threads);
    out += fmt::format("  \"device\": {},\n", json_string(s.device));
    out += fmt::format("  \"output\": {},\n", json_string(s.output));
    out += fmt::format("  \"monitors\": {}\n", s.monitors.empty() ? std::string("null") : json_string(s.monitors));
    return out + "}\n";
}

}  // namespace kiesel::run

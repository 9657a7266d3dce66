#include "kiesel/io/scene_checks.hpp"

#include "kiesel/sim/stability.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace kiesel::io {
namespace {

// x rounded down to `digits` significant digits: a recommended step printed
// this way never exceeds the limit it is derived from.
double floor_significant(double x, int digits) {
    if (!(x > 0) || !std::isfinite(x)) return x;
    const double scale = std::pow(10.0, std::floor(std::log10(x)) - (digits - 1));
    return std::floor(x / scale) * scale;
}

}  // namespace

double rayleigh_time(const Scene& scene) { return sim::rayleigh_time(scene); }

std::vector<std::string> scene_warnings(const Scene& scene) {
    std::vector<std::string> warnings;
    if (scene.particles.empty()) warnings.push_back("the scene has no particles");
    const double tr = rayleigh_time(scene);
    if (std::isfinite(tr) && scene.time_step > 0.2 * tr) {
        warnings.push_back(fmt::format(
            "time_step {:.4g} s is {:.0f} % of the Rayleigh time T_R = {:.4g} s (smallest particle); above 20 % "
            "the integration may be unstable: recommended time_step <= {:.3g} s (0.2 T_R)",
            scene.time_step, 100 * scene.time_step / tr, tr, floor_significant(0.2 * tr, 3)));
    }
    if (scene.save_interval > 0 && scene.time_step > 0 && scene.save_interval < scene.time_step) {
        warnings.push_back(fmt::format(
            "save_interval {:.4g} s is shorter than time_step {:.4g} s: states are saved at most once per step",
            scene.save_interval, scene.time_step));
    }
    return warnings;
}

}  // namespace kiesel::io

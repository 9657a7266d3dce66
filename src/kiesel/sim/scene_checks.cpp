#include "kiesel/sim/scene_checks.hpp"

#include "kiesel/catalog/catalog.hpp"
#include "kiesel/sim/stability.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>

namespace kiesel::sim {
namespace {

// x rounded down to `digits` significant digits: a recommended step printed
// this way never exceeds the limit it is derived from.
double floor_significant(double x, int digits) {
    if (!(x > 0) || !std::isfinite(x)) return x;
    const double scale = std::pow(10.0, std::floor(std::log10(x)) - (digits - 1));
    return std::floor(x / scale) * scale;
}

}  // namespace

std::vector<std::string> scene_warnings(const Scene& scene) {
    std::vector<std::string> warnings = scene.warnings;  // the reader's, first
    if (scene.particles.empty()) warnings.push_back("the scene has no particles");
    const double tr = rayleigh_time(scene);
    if (std::isfinite(tr) && scene.time_step > kMaxRayleighFraction * tr) {
        warnings.push_back(fmt::format(
            "time_step {:.4g} s is {:.3g} % of the Rayleigh time T_R = {:.4g} s (smallest particle); above 20 % "
            "the integration may be unstable: recommended time_step <= {:.3g} s (0.2 T_R)",
            scene.time_step, 100 * scene.time_step / tr, tr, floor_significant(kMaxRayleighFraction * tr, 3)));
    }
    // Solid bonds: the stiffest bond's oscillation time (stability.hpp), with MUSEN's margin of 10.
    const BondTimeStep bt = bond_time_step(scene);
    if (std::isfinite(bt.seconds) && scene.time_step > 0.1 * bt.seconds) {
        const BondSpec& b = scene.bonds[static_cast<std::size_t>(bt.bond)];
        warnings.push_back(fmt::format(
            "time_step {:.4g} s is {:.3g} % of the {} time tau = 2 / omega = {:.4g} s of bond {} (particles {} and {}, "
            "diameter {:.4g} m, material '{}'), the stiffest; above 10 % the bonds may oscillate unstably: "
            "recommended time_step <= {:.3g} s (0.1 tau)",
            scene.time_step, 100 * scene.time_step / bt.seconds, bt.mode, bt.seconds, bt.bond, b.i, b.j, b.diameter,
            scene.materials[static_cast<std::size_t>(b.material)].name, floor_significant(0.1 * bt.seconds, 3)));
    }
    // Fields with a relaxation time (drag): the smallest over the particles.
    for (const ModelSpec& spec : scene.external_fields) {
        const catalog::ModelInfo* info = catalog::find_model(catalog::Family::ExternalField, spec.name);
        if (!info || !info->time_step_limit || scene.particles.empty()) continue;
        std::map<std::string, real> values;
        for (const auto& p : info->parameters) values[p.name] = p.default_value;
        for (const auto& [k, v] : spec.parameters) values[k] = v;
        const catalog::FieldInputs in{values, scene.seed, scene.gravity};
        double limit = std::numeric_limits<double>::infinity();
        std::size_t worst = 0;
        for (std::size_t i = 0; i < scene.particles.size(); ++i) {
            const ParticleInit& p = scene.particles[i];
            const real mass = scene.materials.at(static_cast<std::size_t>(p.material)).density * 4.0 / 3.0 *
                              std::numbers::pi * p.radius * p.radius * p.radius;
            const double t = info->time_step_limit(in, p.radius, mass);
            if (t < limit) {
                limit = t;
                worst = i;
            }
        }
        if (scene.time_step > 0.2 * limit)
            warnings.push_back(fmt::format(
                "time_step {:.4g} s is {:.3g} % of the relaxation time {:.4g} s of field '{}' for particle {} "
                "(radius {:.4g} m): above 20 % the explicit step under-resolves it (beyond 100 % the drag is capped "
                "at m/time_step and the particle moves too fast); recommended time_step <= {:.3g} s",
                scene.time_step, 100 * scene.time_step / limit, limit, spec.name, worst, scene.particles[worst].radius,
                floor_significant(0.2 * limit, 3)));
    }
    // Heat models: the particle with the shortest thermal time step (stability.hpp).
    if (!scene.particles.empty()) {
        const std::size_t i = shortest_thermal_time_step_particle(scene);
        const ThermalTimeStep t = thermal_time_step(scene, i);
        if (scene.time_step > t.seconds) {
            const ParticleInit& p = scene.particles[i];
            const Material& m = scene.materials.at(static_cast<std::size_t>(p.material));
            const double cp = worst_heat_capacity(scene, m);  // present: the particle has a thermal time step
            warnings.push_back(fmt::format(
                "the thermal time step of particle {} (material '{}', radius {:.4g} m, heat_capacity {:.4g} J/(kg K)) "
                "under {} is {:.3g} times shorter than time_step {:.4g} s ({}): the explicit temperature update is "
                "unstable beyond twice it, and the temperatures will blow up; raise heat_capacity of '{}' to at least "
                "{:.3g} J/(kg K), or use time_step <= {:.3g} s",
                i, m.name, p.radius, cp, t.model, scene.time_step / t.seconds, scene.time_step, t.law, m.name,
                cp * scene.time_step / t.seconds, floor_significant(t.seconds, 3)));
        }
    }
    if (scene.save_interval > 0 && scene.time_step > 0 && scene.save_interval < scene.time_step) {
        warnings.push_back(fmt::format(
            "save_interval {:.4g} s is shorter than time_step {:.4g} s: states are saved at most once per step",
            scene.save_interval, scene.time_step));
    }
    return warnings;
}

}  // namespace kiesel::sim

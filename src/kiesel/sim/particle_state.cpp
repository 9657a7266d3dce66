#include "kiesel/sim/particle_state.hpp"

#include <algorithm>
#include <cmath>

#include "kiesel/sim/box_motion.hpp"

namespace kiesel::sim {

namespace {
template <class T>
void permute_array(std::vector<T>& a, const std::vector<std::uint32_t>& from) {
    if (a.empty()) return;  // thermal arrays of runs without temperatures
    std::vector<T> out(a.size());
    for (std::size_t m = 0; m < out.size(); ++m) out[m] = a[from[m]];
    a.swap(out);
}
}  // namespace

void permute_particles(ParticleState& s, const std::vector<std::uint32_t>& from) {
    permute_array(s.position, from);
    permute_array(s.velocity, from);
    permute_array(s.angular_velocity, from);
    permute_array(s.force, from);
    permute_array(s.torque, from);
    permute_array(s.orientation, from);
    permute_array(s.radius, from);
    permute_array(s.contact_radius, from);
    permute_array(s.mass, from);
    permute_array(s.inv_mass, from);
    permute_array(s.inv_inertia, from);
    permute_array(s.material, from);
    permute_array(s.active, from);
    permute_array(s.temperature, from);
    permute_array(s.inv_heat_capacity, from);
}

ParticleState make_particle_state(const Scene& scene, bool temperatures, bool heat) {
    ParticleState s;
    const std::size_t n = scene.particles.size();
    s.position.resize(n);
    s.velocity.resize(n);
    s.angular_velocity.resize(n);
    s.force.assign(n, Vec3{});
    s.torque.assign(n, Vec3{});
    s.orientation.resize(n);
    s.radius.resize(n);
    s.contact_radius.resize(n);
    s.mass.resize(n);
    s.inv_mass.resize(n);
    s.inv_inertia.resize(n);
    s.material.resize(n);
    s.active.assign(n, 1);
    for (std::size_t i = 0; i < n; ++i) {
        const ParticleInit& p = scene.particles[i];
        s.position[i] = p.position;
        s.velocity[i] = p.velocity;
        s.angular_velocity[i] = p.angular_velocity;
        s.orientation[i] = p.orientation;
        s.radius[i] = p.radius;
        s.contact_radius[i] = p.contact_radius > 0 ? p.contact_radius : p.radius;
        s.material[i] = p.material;
        const real rho = scene.materials.at(static_cast<std::size_t>(p.material)).density;
        const real m = rho * 4.0 / 3.0 * M_PI * p.radius * p.radius * p.radius;
        s.mass[i] = m;
        s.inv_mass[i] = 1 / m;
        s.inv_inertia[i] = 1 / (0.4 * m * p.radius * p.radius);
    }
    // A particle given outside a periodic box starts as its image inside (the step keeps it there).
    if (scene.domain.any_periodic()) {
        const PeriodicBox box = box_at(scene.domain, 0);
        for (std::size_t i = 0; i < n; ++i) box.wrap(s.position[i], s.velocity[i]);
    }
    // Slots reserved for inflows wait, inactive, for their step (sim/inflow.hpp).
    for (const InflowSpec& f : scene.inflows)
        std::fill_n(s.active.begin() + f.first, f.particle_count(), std::uint8_t{0});
    if (temperatures) {
        s.temperature.resize(n);
        s.inv_heat_capacity.assign(n, 0);
        for (std::size_t i = 0; i < n; ++i) {
            const ParticleInit& p = scene.particles[i];
            s.temperature[i] = p.temperature > 0 ? p.temperature : scene.initial_temperature;
            if (!heat) continue;
            const Material& mat = scene.materials.at(static_cast<std::size_t>(p.material));
            const auto cp = mat.properties.find("heat_capacity");
            if (cp != mat.properties.end() && cp->second > 0) s.inv_heat_capacity[i] = 1 / (s.mass[i] * cp->second);
        }
    }
    return s;
}

}  // namespace kiesel::sim

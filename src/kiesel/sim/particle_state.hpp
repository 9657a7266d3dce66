#pragma once
#include <cstdint>
#include <vector>

#include "kiesel/core/quat.hpp"
#include "kiesel/core/scene.hpp"

namespace kiesel::sim {

// Particle state as structure of arrays, indexed by particle id (the CPU engine: by memory slot,
// its spatial order, permute_particles). Velocities
// are leap-frog half-step velocities: v(t - dt/2) after a step to t.
struct ParticleState {
    std::vector<Vec3> position, velocity, angular_velocity, force, torque;
    std::vector<Quat> orientation;
    std::vector<real> radius, contact_radius, mass, inv_mass, inv_inertia;
    std::vector<std::int32_t> material;
    std::vector<std::uint8_t> active;
    // Thermal state, only when a model needs it (else empty): K, and
    // 1 / (m c_p) in K/J (0 without heat exchange).
    std::vector<real> temperature, inv_heat_capacity;

    std::size_t size() const { return position.size(); }
};

// Expands the scene's particles; mass and inertia of solid spheres from the
// physical radius and the material density. With `temperatures`, fills the
// thermal state (heat capacities from the materials' `heat_capacity` when
// `heat`). The slots reserved for inflows start inactive.
ParticleState make_particle_state(const Scene& scene, bool temperatures = false, bool heat = false);

// Moves every array of `s` into a new order: slot m takes what slot from[m] held (from: a
// permutation of 0 .. size - 1).
void permute_particles(ParticleState& s, const std::vector<std::uint32_t>& from);

}  // namespace kiesel::sim

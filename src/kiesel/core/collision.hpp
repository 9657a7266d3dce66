#pragma once
// Collision records (docs/results-format.md "/collisions", docs/scene.md "collisions"): what
// one contact did from its first to its last step of contact, as sim::CollisionTracker keeps
// it while the contact lasts and emits it when the contact ends.
#include <cstdint>

#include "kiesel/core/vec3.hpp"

namespace kiesel {

// Which kind of contact a record or an open accumulator is of.
enum class CollisionKind : std::uint8_t {
    ParticleParticle = 0,  // j: the second particle's id (i < j)
    ParticleWall = 1,      // j: the wall's index (scene order)
};

// One contact, accumulated over its steps. Step counts rather than times, so that the times of
// a record are step * dt exactly as the engine's time is.
struct OpenCollision {
    std::uint32_t i = 0;                     // particle id
    std::uint32_t j = 0;                     // particle id (> i) or wall index
    std::uint8_t kind = 0;                   // CollisionKind
    std::uint64_t first_step = 0;            // steps done before the first step of contact
    std::uint64_t last_step = 0;             // steps done after the last step of contact seen so far
    double max_normal_force = 0;             // N, largest F . n (n from j to i; > 0 repulsive)
    double max_force = 0;                    // N, largest |F|
    double impact_normal_velocity = 0;       // m/s, -v_rel . n after the first step (> 0: approaching)
    double impact_tangential_velocity = 0;   // m/s, |v_rel - (v_rel . n) n| after the first step
    double rebound_normal_velocity = 0;      // m/s, v_rel . n after the last step (> 0: separating)
    double rebound_tangential_velocity = 0;  // m/s, like the impact's, after the last step
    double dissipated_energy = 0;            // J, -sum of F . v_rel dt over the steps
    // m/s, v_rel after the last step seen: the relative velocity the next step's force acts with
    // (the energy takes the mean of the velocities before and after each step's force).
    Vec3 last_rel_velocity;
};

// A finished contact, as the results file stores it (times in s).
struct CollisionRecord {
    std::uint32_t i = 0;
    std::uint32_t j = 0;
    std::uint8_t kind = 0;  // CollisionKind
    double start_time = 0;  // s, at the start of the first step of contact
    double end_time = 0;    // s, at the end of the last step of contact
    double max_normal_force = 0;
    double max_force = 0;
    double impact_normal_velocity = 0;
    double impact_tangential_velocity = 0;
    double rebound_normal_velocity = 0;
    double rebound_tangential_velocity = 0;
    double dissipated_energy = 0;

    double duration() const { return end_time - start_time; }
    bool operator==(const CollisionRecord&) const = default;
};

}  // namespace kiesel

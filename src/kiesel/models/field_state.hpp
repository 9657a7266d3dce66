#pragma once
#include <cstdint>

#include "kiesel/core/vec3.hpp"

namespace kiesel::models {

// What an external field model sees of one particle, prepared by the
// engines' integration pass (after the contact forces, before the kick).
struct FieldState {
    Vec3 position;           // m
    Vec3 velocity;           // m/s (the leap-frog half-step velocity v(t - dt/2))
    Vec3 angular_velocity;   // rad/s
    real radius = 0;         // m, physical
    real mass = 0;           // kg
    real temperature = 0;    // K (0 when the run carries no temperatures)
    double time = 0;         // s, the time at which the forces act
    std::uint64_t step = 0;  // index of the step being computed (for counter-based random streams)
    std::uint32_t id = 0;    // particle id (scene order)
};

// A field's action on the particle.
struct FieldResult {
    Vec3 force;     // N
    Vec3 torque;    // N m
    real heat = 0;  // W, into the particle

    KIESEL_HDI FieldResult& operator+=(const FieldResult& o) {
        force += o.force;
        torque += o.torque;
        heat += o.heat;
        return *this;
    }
};

}  // namespace kiesel::models

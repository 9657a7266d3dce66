#pragma once
#include <cstdint>
#include <vector>

#include "kiesel/core/quat.hpp"
#include "kiesel/core/vec3.hpp"

namespace kiesel {

// Rigid-body state of one wall at a saved time: the mesh at that time is the
// initial mesh rotated by `rotation` about the wall's rotation centre, then
// shifted by `offset`.
struct WallState {
    Vec3 offset;           // m, translation since t = 0
    Quat rotation;         // rotation since t = 0
    Vec3 velocity;         // m/s
    Vec3 angular_velocity; // rad/s
    Vec3 force;            // N, total contact force on the wall
    Vec3 torque;           // N m, about the wall's rotation centre
};

// One saved time of a run: the time-dependent particle and wall state.
// Arrays are indexed by particle id (the order of the scene); particles
// that left the domain keep their last state and have active == 0.
struct Frame {
    double time = 0;            // s
    std::uint64_t step = 0;     // time-step counter
    std::vector<Vec3> position;          // m
    std::vector<Vec3> velocity;          // m/s, leap-frog half-step velocity v(time - dt/2)
    std::vector<Vec3> angular_velocity;  // rad/s, at time - dt/2 like velocity
    std::vector<Quat> orientation;
    std::vector<Vec3> force;             // N, total contact force
    std::vector<Vec3> torque;            // N m, total contact torque
    std::vector<std::uint8_t> active;    // 1 = in the simulation
    std::vector<WallState> walls;
    std::uint64_t contacts_pp = 0;       // particle-particle contacts
    std::uint64_t contacts_pw = 0;       // particle-wall contacts
};

}  // namespace kiesel

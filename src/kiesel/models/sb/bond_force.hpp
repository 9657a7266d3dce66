#pragma once
#include <cstdint>

#include "kiesel/core/vec3.hpp"

namespace kiesel::models {

// What a bond law returns for one bond in one step. Unlike a contact model's
// result (contact_state.hpp), the torques come whole: the bond's force acts
// at its middle, so each particle gets the bond's moments plus the moment of
// the force about its own centre, -half x F on both (half = (x_i - x_j)/2:
// i is at +half from the middle and gets F, j is at -half and gets -F). The
// pair's force and torque about any point then sum to zero.
struct BondForce {
    Vec3 force_i;            // N, on particle i; j gets -force_i
    Vec3 torque_i;           // N m, on particle i (bond moments and the moment of force_i about i's centre)
    Vec3 torque_j;           // N m, on particle j
    real normal_force = 0;   // N, signed normal part, > 0 in tension (analysis, results)
    real strain = 0;         // -, (L - L0) / L0
    real heat = 0;           // W, heat flow into i through the bond (j loses it); thermal bond models only
    std::uint8_t broke = 0;  // 1 when the bond broke in this step (then it acts no more: all forces zero)
};

}  // namespace kiesel::models

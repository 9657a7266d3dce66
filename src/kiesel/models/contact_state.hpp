#pragma once
#include "kiesel/core/vec3.hpp"

namespace kiesel::models {

// Geometry and kinematics of one contact, prepared by the driver (CPU loop or
// CUDA kernel) and handed to a model's `evaluate`. The same struct serves
// particle-particle and particle-wall contacts; for a wall, the partner is a
// rigid body of infinite mass and radius (r_eff = R, m_eff = m).
struct ContactState {
    Vec3 normal;                // unit vector from the partner towards particle i
    real overlap = 0;           // m, > 0 in contact
    Vec3 rel_velocity;          // m/s, velocity of i's contact point minus the partner's
    Vec3 rel_angular_velocity;  // rad/s, omega_i - omega_partner (rolling resistance)
    real r_eff = 0;             // m, R* = R_i R_j / (R_i + R_j)
    real m_eff = 0;             // kg, m* = m_i m_j / (m_i + m_j)
};

// What a model returns for particle i. The partner gets -force and
// -rolling_torque; the driver adds the torque of the force about each
// particle's centre from the contact arms.
struct ContactForce {
    Vec3 force;           // N, on particle i
    Vec3 rolling_torque;  // N m, on particle i
    real normal_force = 0;  // N, signed normal component (for analysis)
};

}  // namespace kiesel::models

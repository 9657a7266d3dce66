#pragma once
#include <cstdint>
#include <vector>

#include "kiesel/core/bond_state.hpp"
#include "kiesel/core/collision.hpp"
#include "kiesel/core/quat.hpp"
#include "kiesel/core/vec3.hpp"

namespace kiesel {

// Rigid-body state of one wall at a saved time: the mesh at that time is the
// initial mesh rotated by `rotation` about the wall's (initial) reference
// rotation centre, then shifted by `offset`. The velocities are those of the
// motion from this time to the next step (for a force-driven wall the
// leap-frog half-step values, as the particles'); force and torque those of
// the last step. With the pose, the two motion members are all the state a
// motion program needs to resume bit for bit (sim/wall_set.hpp).
struct WallState {
    Vec3 offset;            // m, translation of the rotation centre since t = 0
    Quat rotation;          // rotation since t = 0
    Vec3 velocity;          // m/s, of the (moving) rotation centre
    Vec3 angular_velocity;  // rad/s
    Vec3 force;             // N, total contact force on the wall
    Vec3 torque;            // N m, about the wall's rotation centre (moved with the wall)
    // Index of the motion interval acting (time or force intervals; 0 for the other kinds),
    // kNoMotionInterval when none acts, and when it started (s).
    std::uint32_t motion_interval = 0;
    double motion_interval_start = 0;
};

// Contact history at a saved time: with the particle state of the frame,
// what a run needs to continue exactly as if it had never stopped (the
// neighbour lists themselves are rebuilt; results do not depend on them).
// Sorted by (first id, second id).
struct ContactHistory {
    std::vector<std::uint32_t> pair_ids;  // 2 per contact: particle ids i < j
    std::vector<Vec3> pair_tangential;    // tangential state of each pair contact (m; N for `hertz`)
    std::vector<std::uint32_t> wall_ids;  // 2 per contact: particle id, triangle id (walls in scene order)
    std::vector<Vec3> wall_tangential;    // likewise, per wall contact
    // Model state beyond the tangential spring (e.g. "adhesive neck formed",
    // "liquid bridge present", as bit flags or a scalar); empty when no
    // model of the run keeps one, else one per contact like the springs.
    std::vector<double> pair_aux;
    std::vector<double> wall_aux;
    // The rolling spring moment (N m) of the EPSD rolling model
    // (rolling_model: epsd); empty when no model of the run uses it, else one
    // per contact like the springs.
    std::vector<Vec3> pair_rolling;
    std::vector<Vec3> wall_rolling;
    // The collision accumulators of the contacts open at this time (scenes with `collisions`
    // only), sorted by (kind, i, j): a resumed run continues them.
    std::vector<OpenCollision> open_collisions;
    double skin_factor = 0;  // the skin tuner's factor, to resume without re-tuning
    bool valid = false;      // false: the file holds no history for this frame

    std::size_t pair_count() const { return pair_tangential.size(); }
    std::size_t wall_count() const { return wall_tangential.size(); }
};

// One saved time of a run: the time-dependent particle and wall state.
// Arrays are indexed by particle id (the order of the scene); particles
// that left the domain keep their last state and have active == 0.
struct Frame {
    double time = 0;                     // s
    std::uint64_t step = 0;              // time-step counter
    std::vector<Vec3> position;          // m
    std::vector<Vec3> velocity;          // m/s, leap-frog half-step velocity v(time - dt/2)
    std::vector<Vec3> angular_velocity;  // rad/s, at time - dt/2 like velocity
    std::vector<Quat> orientation;
    std::vector<Vec3> force;           // N, total contact force
    std::vector<Vec3> torque;          // N m, total contact torque
    std::vector<std::uint8_t> active;  // 1 = in the simulation
    // K, per particle; empty when the run has no thermal model.
    std::vector<double> temperature;
    std::vector<WallState> walls;
    std::uint64_t contacts_pp = 0;  // particle-particle contacts
    std::uint64_t contacts_pw = 0;  // particle-wall contacts
    ContactHistory history;         // for restarts
    // Per solid bond, in the order of Scene::bonds; empty in runs without bonds. The state is
    // what --resume restores (bit for bit) and holds the moments and the broken flag; force and
    // strain are what the bond did in the last step (0 once broken).
    std::vector<BondState> bond_state;
    std::vector<Vec3> bond_force;     // N, the bond's force on its particle i (j gets the opposite)
    std::vector<double> bond_strain;  // -, (L - L0) / L0 in the last step
    // m, per particle, the sum of its drifts since t = 0 (its motion with the periodic wraps left
    // out: the unwrapped position is the initial one plus this); empty in runs without periodic
    // faces.
    std::vector<Vec3> displacement;
    // Collision records (scenes with `collisions` only) completed since the simulator's previous
    // frame: sim::Simulator::frame hands each record out once, in (end time, kind, i, j) order.
    std::vector<CollisionRecord> collisions;

    std::size_t broken_bond_count() const {
        std::size_t n = 0;
        for (const BondState& b : bond_state) n += b.broken;
        return n;
    }

    // Sizes the per-particle arrays for n particles; temperature only with
    // `temperatures` (else empty). Walls and history stay as they are.
    void resize(std::size_t n, bool temperatures) {
        position.resize(n);
        velocity.resize(n);
        angular_velocity.resize(n);
        orientation.resize(n);
        force.resize(n);
        torque.resize(n);
        active.resize(n);
        temperature.resize(temperatures ? n : 0);
    }
};

}  // namespace kiesel

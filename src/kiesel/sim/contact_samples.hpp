#pragma once
// What an engine hands the collision tracker (sim/collision_tracker.hpp) after a step: each
// contact that acted in the step with its force and the relative motion at its contact point.
// Taken only in runs that record collisions, after the step, from the engines' own arrays
// (sample_contacts): the force and reaction loops are those of every other run.
#include <cstdint>
#include <vector>

#include "kiesel/core/vec3.hpp"

namespace kiesel::sim {

// A particle-particle contact of the step (in any order of i and j).
struct PairSample {
    std::uint32_t i, j;  // particle ids
    Vec3 force;          // N, the contact's force on i in the step
    Vec3 normal;         // unit, from j to i, after the step
    Vec3 rel_velocity;   // m/s, of i's contact point relative to j's, after the step
};

// A particle-wall contact of the step with one triangle.
struct WallSample {
    std::uint32_t i;         // particle id
    std::uint32_t triangle;  // global triangle id
    std::uint32_t wall;      // the triangle's wall
    Vec3 force;              // N, on the particle
    Vec3 normal;             // unit, from the wall point to the particle centre, after the step
    Vec3 rel_velocity;       // m/s, of the particle's contact point relative to the wall's
};

struct ContactSamples {
    std::vector<PairSample> pairs;
    std::vector<WallSample> walls;
    bool want_pairs = false;
    bool want_walls = false;
    void clear() {
        pairs.clear();
        walls.clear();
    }
};

}  // namespace kiesel::sim

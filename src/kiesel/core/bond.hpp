#pragma once
#include "kiesel/core/real.hpp"

namespace kiesel {

// One solid bond of the scene as read or generated: a cylinder of diameter `diameter` between the
// centres of particles `i` and `j` (indices into Scene::particles, i < j), unstrained at centre
// distance `initial_length`. Its elastic constants and strengths come from the material
// `material` (youngs_modulus, poisson_ratio and the bond properties, docs/scene.md#bonds).
// SI units. The bond kinematics (area pi d^2/4, I = pi d^4/64, J = 2I) are the models' business.
struct BondSpec {
    int i = 0;                // first particle (the smaller index)
    int j = 0;                // second particle (i < j)
    real diameter = 0;        // m, > 0
    real initial_length = 0;  // m, > 0: the centre distance at creation unless the scene gives it
    int material = 0;         // index into Scene::materials
};

}  // namespace kiesel

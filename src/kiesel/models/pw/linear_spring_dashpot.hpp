#pragma once
// Particle-wall linear_spring_dashpot: the particle-particle law with the wall as a rigid
// partner (R* = R, m* = m, material b = the wall's). Written once, shared by
// both families.
#include "kiesel/models/pp/linear_spring_dashpot.hpp"

namespace kiesel::models {
using WallLinearSpringDashpot = LinearSpringDashpot;
}  // namespace kiesel::models

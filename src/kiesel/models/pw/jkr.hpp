#pragma once
// Particle-wall jkr: the particle-particle law with the wall as a rigid
// partner (R* = R, m* = m, material b = the wall's). Written once, shared by
// both families.
#include "kiesel/models/pp/jkr.hpp"

namespace kiesel::models {
using WallJkr = Jkr;
}  // namespace kiesel::models

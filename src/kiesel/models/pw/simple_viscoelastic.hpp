#pragma once
// Particle-wall simple_viscoelastic: the particle-particle law with the wall as a rigid
// partner (R* = R, m* = m, material b = the wall's). Written once, shared by
// both families.
#include "kiesel/models/pp/simple_viscoelastic.hpp"

namespace kiesel::models {
using WallSimpleViscoElastic = SimpleViscoElastic;
}  // namespace kiesel::models

#pragma once
// Particle-wall Hertz-Mindlin: the particle-particle law with the wall as a
// rigid partner (R* = R, m* = m, E* and G* from the particle's and the
// wall's materials). Written once, shared by both families.
#include "kiesel/models/pp/hertz_mindlin.hpp"

namespace kiesel::models {
using WallHertzMindlin = HertzMindlin;
}  // namespace kiesel::models

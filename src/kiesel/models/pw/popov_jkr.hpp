#pragma once
// Particle-wall popov_jkr: the particle-particle law with the wall as a rigid
// partner (R* = R, m* = m, material b = the wall's). Written once, shared by
// both families.
#include "kiesel/models/pp/popov_jkr.hpp"

namespace kiesel::models {
using WallPopovJkr = PopovJkr;
}  // namespace kiesel::models

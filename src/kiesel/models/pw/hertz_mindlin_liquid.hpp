#pragma once
// Particle-wall Hertz-Mindlin with a liquid bridge: the particle-particle law
// with the wall as a plane partner (R* = R, m* = m). The meniscus force of a
// sphere at a plane is the two-sphere expression with R* = R (the gap
// profile s + r^2/(2R*) is the same), and Lian's rupture distance is used
// for the plane as well. Written once, shared by both families.
#include "kiesel/models/pp/hertz_mindlin_liquid.hpp"

namespace kiesel::models {
using WallHertzMindlinLiquid = HertzMindlinLiquid;
}  // namespace kiesel::models

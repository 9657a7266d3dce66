#pragma once
#include <string>
#include <vector>

#include "kiesel/core/scene.hpp"
#include "kiesel/sim/stability.hpp"  // rayleigh_time

namespace kiesel::sim {

// Human-readable warnings about a scene that is valid but probably not what
// the user wants: time step above 0.2 T_R (states T_R and the recommended
// step), a thermal time step (stability.hpp) shorter than the time step
// (states it, the material and the heat capacity that would do), save
// interval shorter than the time step, no particles.
std::vector<std::string> scene_warnings(const Scene& scene);

}  // namespace kiesel::sim

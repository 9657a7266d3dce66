#pragma once
#include <string>
#include <vector>

#include "kiesel/core/scene.hpp"

namespace kiesel::io {

// Rayleigh time of the scene: the smallest over all particles of
//   T_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766),  G = E / (2 (1 + nu)),
// the time a Rayleigh surface wave needs to cross a particle. A stable
// Hertzian DEM step is a fraction (typically <= 20 %) of it.
// +infinity when the scene has no particles.
double rayleigh_time(const Scene& scene);

// Human-readable warnings about a scene that is valid but probably not what
// the user wants: time step above 0.2 T_R (states T_R and the recommended
// step), save interval shorter than the time step, no particles.
std::vector<std::string> scene_warnings(const Scene& scene);

}  // namespace kiesel::io

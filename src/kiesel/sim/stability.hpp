#pragma once
#include <cstdint>
#include <string>

#include "kiesel/contact/limits.hpp"
#include "kiesel/core/scene.hpp"

namespace kiesel::sim {

// Rayleigh time of the scene: the smallest over all particles of
//   T_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766),  G = E / (2 (1 + nu)),
// the time a Rayleigh surface wave needs to cross a particle. A stable
// Hertzian DEM step is a fraction (typically <= 20 %) of it.
// +infinity when the scene has no particles.
double rayleigh_time(const Scene& scene);

// The blow-up limits (contact/limits.hpp), as the reports name them.
using contact::kMaxOverlapFraction;
using contact::kMaxStepTravelFraction;

enum class BlowUp { NonFinite, Overlap, WallOverlap, Speed, TooManyWallTriangles };

// Throws SimulationError naming the particle (and partner), the time and
// the likely cause, judged from the time step against the Rayleigh time.
[[noreturn]] void report_blow_up(const Scene& scene, BlowUp kind, std::uint64_t particle, std::int64_t partner,
                                 double value, double time, std::uint64_t step);

}  // namespace kiesel::sim

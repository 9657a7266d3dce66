#pragma once
#include <cstdint>
#include <string>

#include "kiesel/core/scene.hpp"

namespace kiesel::sim {

// Rayleigh time of the scene: the smallest over all particles of
//   T_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766),  G = E / (2 (1 + nu)),
// the time a Rayleigh surface wave needs to cross a particle. A stable
// Hertzian DEM step is a fraction (typically <= 20 %) of it.
// +infinity when the scene has no particles.
double rayleigh_time(const Scene& scene);

// Limits past which a run is stopped as blown up. Hertz contacts are
// meant for overlaps of a few per cent of the radius; a quarter of the
// radius means the contact has been run through. A particle moving more
// than a quarter of its radius per step skips through contacts.
constexpr double kMaxOverlapFraction = 0.25;     // of the smaller radius
constexpr double kMaxStepTravelFraction = 0.25;  // |v| dt / R

enum class BlowUp { NonFinite, Overlap, WallOverlap, Speed, TooManyWallTriangles };

// Throws SimulationError naming the particle (and partner), the time and
// the likely cause, judged from the time step against the Rayleigh time.
[[noreturn]] void report_blow_up(const Scene& scene, BlowUp kind, std::uint64_t particle, std::int64_t partner,
                                 double value, double time, std::uint64_t step);

}  // namespace kiesel::sim

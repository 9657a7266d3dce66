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

// The largest time step the scene checks accept without a warning, as a fraction of T_R.
inline constexpr double kMaxRayleighFraction = 0.2;

// The blow-up limits (contact/limits.hpp), as the reports name them.
using contact::kMaxOverlapFraction;
using contact::kMaxStepTravelFraction;

// The thermal time step of a particle: its heat capacity m c_p over the
// largest thermal conductance G (W/K) one contact or field of the scene's
// heat models gives it, tau = m c_p / G, the time in which that exchange
// alone would close the temperature difference. The explicit temperature
// update T += dt Q / (m c_p) is unstable beyond dt = 2 tau (less with several
// contacts), so time_step must stay well below tau. The contact areas are
// taken at the blow-up overlap (kMaxOverlapFraction of the radius), the
// largest a run allows, so tau is the shortest a run can meet:
//   heat_transfer (wall):   G = f h pi R d,  d = 0.25 R     tau = m c_p / (h A)
//   heat_conduction (pair): G = 2 k a,  a = sqrt(R* d), R* = R/2, d = 0.25 R
//                           (k: the largest conductivity of a pair the particle's material can form)
//   heat_exchange (field):  G = 4 pi R^2 (h + 4 eps sigma T_max^3)
//   heat_conduction (solid bond): G = f k A / L0, the largest over the particle's bonds
// +infinity (and `model` empty) when no heat model changes its temperature.
// Where heat_capacity or thermal_conductivity is a temperature law (the run follows it), c_p is
// the law's smallest and k its largest value over the temperatures the run can reach: between
// the lowest and the highest of the particles' initial temperatures, heat_transfer's
// wall_temperature and heat_exchange's temperature_start and _end (heat flows only down the
// temperature differences, so no particle leaves that span), within the law's range.
struct ThermalTimeStep {
    double seconds;     // tau
    std::string model;  // the heat model that sets it
    std::string law;    // "m c_p / (h A)" etc., with the values
};
ThermalTimeStep thermal_time_step(const Scene& scene, std::size_t particle);

// Material m's heat capacity as thermal_time_step takes it (J/(kg K)): its law's smallest over
// the temperatures the run can reach, or its constant.
double worst_heat_capacity(const Scene& scene, const Material& m);

// The particle with the shortest thermal time step (0 when none has one).
std::size_t shortest_thermal_time_step_particle(const Scene& scene);

// The oscillation time of the stiffest solid bond: for bond b between
// particles of masses m_i, m_j and moments of inertia I_i = 0.4 m_i R_i^2, I_j,
// its stiffest mode of the free pair,
//   omega^2 = max(E A / L0 / m*, G A / L0 / m*, E I / L0 / I*, G J / L0 / I*),
//   m* = m_i m_j / (m_i + m_j), I* = I_i I_j / (I_i + I_j),
// (stretching, shear, bending and torsion), and tau = 2 / omega, the step at
// which the leap-frog of that mode alone turns unstable. MUSEN's recommended
// step takes 2 sqrt(m_min / (E A / L)) over the bonds and recommends a tenth
// of it; the pair's reduced mass and the rotational modes make tau shorter
// (an honest bound: a particle in a packing has several bonds, so the step
// should stay well below it). +infinity (bond -1) without bonds.
struct BondTimeStep {
    double seconds;     // tau
    std::int64_t bond;  // the bond that sets it
    std::string mode;   // "stretching", "shear", "bending" or "torsion"
};
BondTimeStep bond_time_step(const Scene& scene);

enum class BlowUp { NonFinite, Overlap, WallOverlap, Speed, TooManyWallTriangles, Temperature };

// Which blow-up a particle shows that the step flagged as non-finite
// (contact::ParticleStepOutcome::non_finite): Temperature when its motion is
// finite and only its temperature is not finite or below 0 K (with
// `thermal`), else NonFinite.
BlowUp non_finite_kind(const Vec3& position, const Vec3& velocity, bool thermal, double temperature);

// Throws SimulationError naming the particle (and partner), the time and
// the likely cause, judged from the time step against the Rayleigh time
// (for Temperature, `value` is the temperature in K, and the cause is judged
// from the particle's thermal time step).
[[noreturn]] void report_blow_up(const Scene& scene, BlowUp kind, std::uint64_t particle, std::int64_t partner,
                                 double value, double time, std::uint64_t step);

}  // namespace kiesel::sim

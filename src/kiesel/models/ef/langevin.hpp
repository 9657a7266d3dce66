#pragma once
// Brownian motion of particles in a liquid at rest (Langevin thermostat):
//   F = [-gamma v + sqrt(2 gamma k_B T / dt) xi] / (1 + gamma dt / (2 m)),  gamma = 6 pi mu R
// xi: three independent standard normal numbers per particle and step,
// drawn from the counter-based stream of (scene seed, particle id, step)
// (counter_rng.hpp): no generator state, any thread count or engine gives
// the same numbers, and a restart continues exactly.
//
// Why the factor 1/(1 + gamma dt/(2m)): with it the engines' explicit
// velocity update v += dt F/m is the trapezoidal (implicit-midpoint)
// discretisation of m dv = -gamma v dt + sqrt(2 gamma k_B T) dW. For a free
// particle that scheme gives the exact equipartition <v_x^2> = k_B T/m and
// the exact diffusion coefficient D = k_B T/gamma of the leap-frog positions
// at ANY time step, and it is unconditionally stable. The plain form
// (without the factor) is its small-dt limit; it would heat the particles
// by a factor 1/(1 - gamma dt/(2m)) and blow up for dt > 2 m/gamma.
// Optional rotational diffusion, the same with gamma_r = 8 pi mu R^3 and
// I = 2/5 m R^2.
//
// Temperature: the particle's own when the run carries temperatures (some
// model of the run uses them), else the parameter.
#include <cmath>
#include <cstdint>

#include "kiesel/core/constants.hpp"
#include "kiesel/models/ef/counter_rng.hpp"
#include "kiesel/models/field_state.hpp"

namespace kiesel::models {

struct Langevin {
    static constexpr const char* kName = "langevin";
    static constexpr real kBoltzmann = 1.380649e-23;  // J/K (exact, SI 2019)

    struct Params {
        real viscosity = 0;    // Pa s, liquid (dynamic)
        real temperature = 0;  // K, used when particles carry no temperature
        bool rotational = false;
        std::uint64_t seed = 0;  // the scene's seed
    };

    // Damping and noise of one degree of freedom with friction `gamma` and
    // inertia `inertia` (mass or moment of inertia): returns the generalised
    // force for velocity `v` and normal number `xi`.
    KIESEL_HDI static real thermostat(real gamma, real inertia, real kt, real v, real xi, real dt) {
        const real scale = 1 / (1 + gamma * dt / (2 * inertia));
        return scale * (-gamma * v + sqrt(2 * gamma * kt / dt) * xi);
    }

    KIESEL_HDI static FieldResult evaluate(const Params& p, const FieldState& s, real dt) {
        const real kt = kBoltzmann * (s.temperature > 0 ? s.temperature : p.temperature);
        FieldResult r;
        {
            const real gamma = 6 * kPi * p.viscosity * s.radius;
            const rng::NormalPair a = rng::counter_normals(p.seed, s.id, s.step, rng::kStreamLangevinForce, 0);
            const rng::NormalPair b = rng::counter_normals(p.seed, s.id, s.step, rng::kStreamLangevinForce, 1);
            r.force = {thermostat(gamma, s.mass, kt, s.velocity.x, a.z0, dt),
                       thermostat(gamma, s.mass, kt, s.velocity.y, a.z1, dt),
                       thermostat(gamma, s.mass, kt, s.velocity.z, b.z0, dt)};
        }
        if (p.rotational) {
            const real gamma = 8 * kPi * p.viscosity * s.radius * s.radius * s.radius;
            const real inertia = 0.4 * s.mass * s.radius * s.radius;
            const rng::NormalPair a = rng::counter_normals(p.seed, s.id, s.step, rng::kStreamLangevinTorque, 0);
            const rng::NormalPair b = rng::counter_normals(p.seed, s.id, s.step, rng::kStreamLangevinTorque, 1);
            const Vec3& w = s.angular_velocity;
            r.torque = {thermostat(gamma, inertia, kt, w.x, a.z0, dt), thermostat(gamma, inertia, kt, w.y, a.z1, dt),
                        thermostat(gamma, inertia, kt, w.z, b.z0, dt)};
        }
        return r;
    }
};

}  // namespace kiesel::models

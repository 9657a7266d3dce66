#pragma once
// The per-particle end of a time step, written once for both engines: with
// the particle's contact sums in hand, store them as saved, add the fields,
// the heat, kick, drift and rotate, then check the new state. The CPU engine
// calls it from its OpenMP loop, the device engine from its GatherIntegrate
// functor; both keep their own loops, reductions and reports.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "kiesel/contact/limits.hpp"
#include "kiesel/core/hd.hpp"
#include "kiesel/core/quat.hpp"
#include "kiesel/core/thermal_law.hpp"
#include "kiesel/core/vec3.hpp"
#include "kiesel/integrate/leapfrog.hpp"
#include "kiesel/models/field_state.hpp"

namespace kiesel::contact {

// The particle arrays of an engine as raw pointers, named as in
// sim::ParticleState (structure of arrays, one entry per particle in the
// engine's memory order). Arrays a caller does not need may be null: the
// thermal pair without temperatures, position_at_build outside the step.
struct ParticleArrays {
    Vec3 *position, *velocity, *angular_velocity;  // m, m/s, rad/s
    Quat* orientation;
    Vec3 *force, *torque;  // N, N m: contact forces and torques of the last step
    const real *radius, *contact_radius, *mass, *inv_mass, *inv_inertia;
    const std::int32_t* material;
    std::uint8_t* active;
    real* temperature;              // K; runs with temperatures only
    const real* inv_heat_capacity;  // 1 / (m c_p) in K/J; runs with temperatures only
    const Vec3* position_at_build;  // m, at the last neighbour-list build
    // Per material, its thermal laws (sim::LawTables::thermal): null in runs whose heat
    // capacities and conductivities are all constants, which then take inv_heat_capacity.
    const ThermalLaw* thermal_law;
};

// What one step is for every particle.
struct StepConstants {
    Vec3 gravity;  // m/s^2
    real dt;       // s
    real kick_dt;  // s: dt, or dt / 2 in the first step (integrate::kick_dt)
    double time;   // s, at the start of the step (for the fields)
    std::uint64_t step;
    bool bounded;     // particles leaving [domain_min, domain_max] become inactive
    Vec3 domain_min;  // m
    Vec3 domain_max;  // m
    // false: disp2 only for the particles that leave the domain, not read from
    // position_at_build for the others (the CPU engine bounds their displacement by their speeds
    // in steps where no list can have expired, see CpuEngine::travel_bound_).
    bool displacement = true;
    // (kMaxStepTravelFraction r_min)^2 with r_min the smallest radius, or 0: a particle whose
    // step |v|^2 dt^2 is at most this is not too fast, whatever its radius, which is then not read.
    real travel2_floor = 0;  // m^2
    // false: the orientation is neither read nor turned (Scene::orientations).
    bool rotate = true;
};

// What the end of the step found for one particle.
struct ParticleStepOutcome {
    real disp2 = 0;   // m^2, squared displacement since the list build (see StepConstants::displacement)
    real speed2 = 0;  // m^2/s^2, |v|^2 of the drift; 0 when non_finite
    // Position, velocity or temperature not finite, or the temperature below 0 K
    // (results_check.cpp's rule), or outside the range of a thermal law of the particle's
    // material; nothing else was checked. sim::non_finite_kind tells which.
    bool non_finite = false;
    bool too_fast = false;     // |v| dt above kMaxStepTravelFraction of the radius
    bool left_domain = false;  // and made inactive
};

// Fields as the step calls them: `on()` says whether any acts, `id_of(i)` is
// the particle id of memory slot i, `(state, dt)` the action. NoFields
// compiles the field code out; an engine passes its own callable otherwise
// (the CPU engine's calls an out-of-line function, see cpu_engine.cpp).
struct NoFields {
    KIESEL_HDI bool on() const { return false; }
    template <class Index>
    KIESEL_HDI std::uint32_t id_of(Index i) const {
        return static_cast<std::uint32_t>(i);
    }
    KIESEL_HDI models::FieldResult operator()(const models::FieldState&, real) const { return {}; }
};

// The checks of particle i's new state (x, v: its position and velocity, as just stored;
// temperature, law_undefined: its new temperature and whether a thermal law is undefined there,
// with `thermal`): what end_particle_step returns. Called on its own for the particles of a block
// (end_particle_steps) that need it.
template <class Index>
KIESEL_HD KIESEL_FORCEINLINE ParticleStepOutcome assess_particle_step(const ParticleArrays& p, Index i, const Vec3& x,
                                                                      const Vec3& v, real temperature, bool thermal,
                                                                      bool law_undefined, const StepConstants& c) {
    ParticleStepOutcome out;
    // NaN or infinity anywhere makes the sum non-finite, and s - s is then not 0: one test for the
    // state, the temperature included. The angular velocity is not summed (3 instructions a
    // particle, +0.8 % on B1): a non-finite torque makes it non-finite, and the tangential
    // forces, hence the velocity, follow in the next step.
    real sum = x.x + x.y + x.z + v.x + v.y + v.z;
    if (thermal) sum += temperature;  // compiled out where `thermal` is a constant false
    if (!(sum - sum == 0) || (thermal && (temperature < 0 || law_undefined))) {
        out.non_finite = true;
        return out;
    }
    out.speed2 = norm2(v);
    const real step2 = out.speed2 * c.dt * c.dt;
    if (step2 > c.travel2_floor) {
        const real travel = kMaxStepTravelFraction * p.radius[i];
        out.too_fast = step2 > travel * travel;
    }
    const bool leaves = c.bounded && (x.x < c.domain_min.x || x.y < c.domain_min.y || x.z < c.domain_min.z ||
                                      x.x > c.domain_max.x || x.y > c.domain_max.y || x.z > c.domain_max.z);
    if (c.displacement || leaves) out.disp2 = norm2(x - p.position_at_build[i]);
    if (leaves) {
        p.active[i] = 0;
        out.left_domain = true;
    }
    return out;
}

// Particle i (active) after its contacts: f and t are the sums of its
// contact forces and torques, q its contact heat (W; used with `thermal`),
// ti its temperature at the start of the step (0 without temperatures).
// `thermal` is a compile-time constant where the caller can make it one;
// Index is the caller's loop index type (the CPU's size_t, the device's
// 32-bit thread index), so that the address arithmetic stays as it was.
// Forced inline: called out of line (as GCC chose), the Vec3 arguments went through the stack
// and every array pointer was reloaded from `p`, ~150 instructions a particle (callgrind, B1).
template <class Index, class Fields>
KIESEL_HD KIESEL_FORCEINLINE ParticleStepOutcome end_particle_step(const ParticleArrays& p, Index i, Vec3 f, Vec3 t,
                                                                   real q, real ti, bool thermal, const Fields& fields,
                                                                   const StepConstants& c) {
    p.force[i] = f;  // contact forces only, as saved
    p.torque[i] = t;
    if (fields.on()) {
        const models::FieldState fs{p.position[i], p.velocity[i], p.angular_velocity[i], p.radius[i], p.mass[i], ti,
                                    c.time,        c.step,        fields.id_of(i)};
        const models::FieldResult fr = fields(fs, c.dt);
        f += fr.force;
        t += fr.torque;
        q += fr.heat;
    }
    real temperature = 0;  // ti is the stored temperature: no reload
    bool law_undefined = false;
    if (thermal) {
        if (!p.thermal_law) {
            temperature = ti + c.dt * q * p.inv_heat_capacity[i];
        } else {
            // The heat capacity at the temperatures of the step (thermal_law.hpp); the new
            // temperature must lie where the material's laws are defined.
            const ThermalLaw& law = p.thermal_law[p.material[i]];
            if (law.heat_capacity_follows) {
                const real e = c.dt * q;
                const real change = temperature_change(law.heat_capacity, p.mass[i], ti, e);
                // Not finite: the midpoint left the law's range. The explicit step (cp at ti, where
                // the law is defined) is then the temperature the report names.
                temperature = is_finite(change) ? ti + change : ti + e / (p.mass[i] * evaluate(law.heat_capacity, ti));
                law_undefined = !is_finite(change);
            } else {
                temperature = ti + c.dt * q * p.inv_heat_capacity[i];
            }
            law_undefined = law_undefined || !thermal_laws_defined_at(law, temperature);
        }
        p.temperature[i] = temperature;
    }
    // In registers, stored once: the checks below read them back without a reload.
    Vec3 x = p.position[i], v = p.velocity[i], w = p.angular_velocity[i];
    integrate::kick_drift(x, v, f * p.inv_mass[i] + c.gravity, c.kick_dt, c.dt);
    integrate::kick(w, t * p.inv_inertia[i], c.kick_dt);
    p.position[i] = x;
    p.velocity[i] = v;
    p.angular_velocity[i] = w;
    if (c.rotate) integrate::rotate_orientation(p.orientation[i], w, c.dt);
    return assess_particle_step(p, i, x, v, temperature, thermal, law_undefined, c);
}

// Block of particles [i0, i0 + B) of the CPU engine, all active, in a run without temperatures or
// fields, with their contact sums f and t: end_particle_step's arithmetic, component by component
// in flat arrays, which the compiler vectorises across the block. The same operations in the same
// order on every component (and no contraction: CMakeLists.txt), so the same bits as one particle
// at a time. One particle's scalar step is a long dependent chain (sums, kick, drift, checks) that
// stalled the CPU's loop (perf: the finite test's line was 9 % of B1).
// Returns false where some particle needs assess_particle_step for its outcome (a state not
// finite, a step long enough to be measured against its radius, a place outside the domain):
// every state is advanced then, and disp2_max and speed2_max are left as they were.
template <int B>
inline bool end_particle_steps(const ParticleArrays& p, std::size_t i0, const Vec3 (&f)[B], const Vec3 (&t)[B],
                               const StepConstants& c, real& disp2_max, real& speed2_max) {
    static_assert(sizeof(Vec3) == 3 * sizeof(real), "Vec3 is three packed reals");
    constexpr int N = 3 * B;
    real fx[N], tx[N], x[N], v[N], w[N], im[N], ii[N], g[N];
    std::memcpy(fx, f, sizeof fx);
    std::memcpy(tx, t, sizeof tx);
    std::memcpy(p.force + i0, f, sizeof fx);  // contact forces only, as saved
    std::memcpy(p.torque + i0, t, sizeof tx);
    std::memcpy(x, p.position + i0, sizeof x);
    std::memcpy(v, p.velocity + i0, sizeof v);
    std::memcpy(w, p.angular_velocity + i0, sizeof w);
    for (int l = 0; l < B; ++l)
        for (int d = 0; d < 3; ++d) {
            im[3 * l + d] = p.inv_mass[i0 + l];
            ii[3 * l + d] = p.inv_inertia[i0 + l];
            g[3 * l + d] = c.gravity[d];
        }
    // integrate::kick_drift and integrate::kick, per component.
    for (int k = 0; k < N; ++k) {
        v[k] = v[k] + (fx[k] * im[k] + g[k]) * c.kick_dt;
        x[k] = x[k] + v[k] * c.dt;
        w[k] = w[k] + (tx[k] * ii[k]) * c.kick_dt;
    }
    std::memcpy(p.position + i0, x, sizeof x);
    std::memcpy(p.velocity + i0, v, sizeof v);
    std::memcpy(p.angular_velocity + i0, w, sizeof w);
    if (c.rotate)
        for (int l = 0; l < B; ++l)
            integrate::rotate_orientation(p.orientation[i0 + l], Vec3{w[3 * l], w[3 * l + 1], w[3 * l + 2]}, c.dt);
    // assess_particle_step's tests, its sums in its order.
    bool rare = false;
    real d2 = disp2_max, s2 = speed2_max;
    for (int l = 0; l < B; ++l) {
        const real *xl = x + 3 * l, *vl = v + 3 * l;
        const real sum = xl[0] + xl[1] + xl[2] + vl[0] + vl[1] + vl[2];
        const real speed2 = vl[0] * vl[0] + vl[1] * vl[1] + vl[2] * vl[2];
        const bool leaves = c.bounded && (xl[0] < c.domain_min.x || xl[1] < c.domain_min.y || xl[2] < c.domain_min.z ||
                                          xl[0] > c.domain_max.x || xl[1] > c.domain_max.y || xl[2] > c.domain_max.z);
        rare = rare | !(sum - sum == 0) | (speed2 * c.dt * c.dt > c.travel2_floor) | leaves;
        s2 = std::max(s2, speed2);
        if (c.displacement) {
            const Vec3& b = p.position_at_build[i0 + l];
            const real dx = xl[0] - b.x, dy = xl[1] - b.y, dz = xl[2] - b.z;
            d2 = std::max(d2, dx * dx + dy * dy + dz * dz);
        }
    }
    if (rare) return false;
    disp2_max = d2;
    speed2_max = s2;
    return true;
}

}  // namespace kiesel::contact

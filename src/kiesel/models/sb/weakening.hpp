#pragma once
#include <cmath>
#include <cstdint>

#include "kiesel/models/ef/counter_rng.hpp"
#include "kiesel/models/sb/bond_force.hpp"
#include "kiesel/models/sb/bond_inputs.hpp"
#include "kiesel/models/sb/bond_plasticity.hpp"
#include "kiesel/models/sb/bond_state.hpp"
#include "kiesel/models/sb/elastic.hpp"

namespace kiesel::models {

// The weakening solid bond (MUSEN's ModelSBWeakening): the elastic bond
// (elastic.hpp) that loses a random part of its load each time a stress
// passes the yield strength Y. In a step where the trial normal stress
// sigma* = E (eps - eps_p) exceeds Y in size, the plastic strain takes all
// but a random fraction w u_n of it,
//   eps_p = eps - w u_n sigma* / E,  so  sigma = w u_n sigma*,
// and where the shear stress G |xi - xi_p| / L0 exceeds Y, the slip takes
// all but w u_t of the elastic tangential displacement,
//   xi - xi_p <- w u_t (xi - xi_p).
// w is the weakening factor (0 <= w <= 1), u_n and u_t uniform in (0, 1).
// After a drop the bond reloads with its full E and G from the new plastic
// parts: its secant stiffness sigma / eps is what weakens, a saw-tooth under
// steady loading. Moments stay elastic. The bond breaks by its total strain
// (eps > eps_t or eps < -eps_c, each 0: off).
//
// The draws are Philox4x32-10 (ef/counter_rng.hpp) of the counter
// (bond id, step, stream kStreamBondWeakening) under the scene's seed: one
// call per bond and step gives u_n (first two words) and u_t (last two), a
// pure function of (seed, bond, step), so every engine, thread count and
// resumed run draws the same numbers. The model keeps no random state
// (model_state stays 0).
//
// Where this differs from MUSEN, which looks wrong:
//   - MUSEN draws rand() / RAND_MAX on the CPU, a generator shared by all
//     threads (no thread safety, results depend on the order in which the
//     threads reach it), and on the GPU from cuRAND states seeded 1234 per
//     thread index of the launch (the numbers depend on the grid and on
//     which thread a bond falls to): the two engines, and runs on different
//     thread counts, differ. Here the draw belongs to the bond and the step.
//   - rand() / RAND_MAX can be 0 (the bond loses all of its stress); here
//     u is in (0, 1).
//   - MUSEN breaks in compression at -2 BREAKAGE_STRAIN, a factor 2 written
//     in the code; here the compressive fracture strain is its own
//     parameter (MUSEN's: 2 x BREAKAGE_STRAIN where COMPRESSIVE_BREAK is on).
struct WeakeningBond {
    static constexpr const char* kName = "weakening";

    struct Params {
        real youngs_modulus = 0;               // Pa, E of the bond material
        real shear_modulus = 0;                // Pa, G = E / (2 (1 + nu))
        real yield_strength = 0;               // Pa, Y (normal, either sign, and shear)
        real weakening_factor = 0.5;           // -, w: largest share of the load a yielding bond keeps
        real fracture_strain_tension = 0.1;    // -, eps_t (0: off)
        real fracture_strain_compression = 0;  // -, eps_c (0: off)
    };

    using State = BondState;

    // The two uniforms of a bond in a step (the header comment).
    struct Draws {
        real normal = 0;
        real tangential = 0;
    };

    KIESEL_HDI static Draws draws(std::uint64_t seed, std::uint32_t bond, std::uint64_t step) {
        const rng::Words4 ctr{{bond, static_cast<std::uint32_t>(step), static_cast<std::uint32_t>(step >> 32),
                               rng::kStreamBondWeakening << 16}};
        const rng::Words4 r =
            rng::philox4x32_10(ctr, static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32));
        return {rng::uniform_open(r.w[0], r.w[1]), rng::uniform_open(r.w[2], r.w[3])};
    }

    KIESEL_HDI static BondForce evaluate(const Params& p, const BondInputs& in, State& s) {
        if (s.broken) return {};
        const BondGeometry& g = in.geometry;
        const ElasticBondLoad l = elastic_bond_load(p.youngs_modulus, p.shear_modulus, g, in.kinematics, s, in.dt);
        real sigma = p.youngs_modulus * (l.strain - s.normal_plastic_strain);
        Vec3 xi_e = elastic_tangential(s);
        const bool normal_yields = fabs(sigma) > p.yield_strength;
        const bool shear_yields = tangential_stress(p.shear_modulus, g.initial_length, xi_e) > p.yield_strength;
        if (normal_yields || shear_yields) {
            const Draws u = draws(in.seed, in.bond, in.step);
            if (normal_yields) {
                const real keep = p.weakening_factor * u.normal;
                s.normal_plastic_strain = l.strain - keep * sigma / p.youngs_modulus;
                sigma *= keep;
            }
            if (shear_yields) {
                xi_e = xi_e * (p.weakening_factor * u.tangential);
                set_elastic_tangential(s, xi_e);
            }
        }
        const bool breaks = breaks_by_strain(l.strain, p.fracture_strain_tension, p.fracture_strain_compression);
        return plastic_bond_force(p.shear_modulus, g, in.kinematics, s, l.strain, sigma, xi_e, breaks);
    }
};

}  // namespace kiesel::models

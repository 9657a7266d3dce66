#pragma once
#include <cmath>

#include "kiesel/models/sb/bond_breakage.hpp"
#include "kiesel/models/sb/bond_force.hpp"
#include "kiesel/models/sb/bond_inputs.hpp"
#include "kiesel/models/sb/bond_plasticity.hpp"
#include "kiesel/models/sb/bond_state.hpp"
#include "kiesel/models/sb/elastic.hpp"

namespace kiesel::models {

// The linear plastic solid bond (MUSEN's ModelSBLinearPlastic): the elastic
// bond (elastic.hpp) whose normal part loads along a softer line than it
// unloads. Unloading and reloading go with the bond's Young's modulus
// E = K_u, first loading with K_l = r E (0 < r <= 1, `loading_ratio`):
//   a bilinear hysteresis, written as 1D plasticity with linear isotropic
//   hardening of modulus H = K_l K_u / (K_u - K_l) and no initial yield
//   stress, so that the tangent on the loading line is K_u H / (K_u + H) = K_l.
// State: eps_p (normal_plastic_strain) and the current yield stress
// sigma_y = model_state (Pa, >= 0; the largest |stress| carried on a loading
// line so far). Each step, from the total strain eps:
//   sigma* = E (eps - eps_p), f = |sigma*| - sigma_y;
//   f <= 0: elastic, sigma = sigma*;
//   f > 0:  eps_p += sign(sigma*) f (1 - r) / E, sigma_y += r f,
//           sigma = sign(sigma*) sigma_y.
// The return is exact for any step: first loading gives sigma = K_l eps and
// eps_p = eps (1 - K_l / K_u), as MUSEN's, unloading follows E down to
// sigma = -sigma_y (reversed yield, then a loading line of slope K_l in
// compression), and a step that ends on a loading line lands on it.
// Shear, torsion and bending are the elastic bond's (E, G); breakage is the
// elastic bond's criterion (bond_breakage.hpp) on the actual stresses, with
// sigma_n = sigma (not E eps) and "stretched" meaning sigma > 0.
//
// Where this differs from MUSEN, which looks wrong:
//   - MUSEN takes the plastic branch only where the bond material's normal
//     stiffness (its Young's modulus) is <= 2 Pa and then multiplies KLoad
//     and KUnLoad by it: E is abused as a dimensionless switch and scale, so
//     that KLoad E and KUnLoad E are the moduli. Any real bond material
//     (E > 2 Pa) makes the bond purely elastic with E, silently; a plastic
//     one has shear, torsion and bending stiffnesses of G, E <= 2 Pa, i.e.
//     none. Here E is the unloading modulus and drives shear and bending
//     as in the elastic bond, and r = KLoad / KUnLoad is the loading slope's
//     share of it: always plastic (r = 1 is elastic).
//   - MUSEN's switch |K_u (eps - eps_p)| > |K_l eps| compares magnitudes of
//     stresses of opposite sign: unloading a bond stretched plastically
//     into compression, the stress jumps from compression to K_l eps > 0
//     (tension) as soon as the compressive trial stress exceeds K_l eps in
//     size, and back. The hardening form above is the same law wherever the
//     signs agree and continuous everywhere.
struct LinearPlasticBond {
    static constexpr const char* kName = "linear_plastic";

    struct Params {
        real youngs_modulus = 0;       // Pa, E = K_u: unloading and reloading, shear and bending as the elastic bond
        real shear_modulus = 0;        // Pa, G = E / (2 (1 + nu))
        real normal_strength = 0;      // Pa, sigma_max
        real tangential_strength = 0;  // Pa, tau_max
        real loading_ratio = 0.5;      // -, r = K_l / K_u in (0, 1] (MUSEN: KLoad / KUnLoad)
        BondBreakage breakage = BondBreakage::Combined;
    };

    using State = BondState;

    KIESEL_HDI static BondForce evaluate(const Params& p, const BondInputs& in, State& s) {
        if (s.broken) return {};
        const BondGeometry& g = in.geometry;
        const BondKinematics& k = in.kinematics;
        const ElasticBondLoad l = elastic_bond_load(p.youngs_modulus, p.shear_modulus, g, k, s, in.dt);
        const real sigma = hardening_normal(p.youngs_modulus, p.loading_ratio, l.strain, s);
        const bool breaks = bond_breaks(p.breakage, p.normal_strength, p.tangential_strength, g,
                                        sigma / p.youngs_modulus, sigma * g.area, l.f_t, s);
        return plastic_bond_force(p.shear_modulus, g, k, s, l.strain, sigma, elastic_tangential(s), breaks);
    }

    // The return of the header comment; updates eps_p and sigma_y, returns sigma (Pa).
    KIESEL_HDI static real hardening_normal(real youngs_modulus, real ratio, real strain, BondState& s) {
        const real trial = youngs_modulus * (strain - s.normal_plastic_strain);
        const real excess = fabs(trial) - s.model_state;
        if (excess <= 0) return trial;
        const real sign = trial > 0 ? real(1) : real(-1);
        s.normal_plastic_strain += sign * excess * (1 - ratio) / youngs_modulus;
        s.model_state += ratio * excess;
        return sign * s.model_state;
    }
};

}  // namespace kiesel::models

#pragma once
#include <cmath>

#include "kiesel/models/sb/bond_breakage.hpp"
#include "kiesel/models/sb/bond_force.hpp"
#include "kiesel/models/sb/bond_inputs.hpp"
#include "kiesel/models/sb/bond_plasticity.hpp"
#include "kiesel/models/sb/bond_state.hpp"
#include "kiesel/models/sb/elastic_perfectly_plastic.hpp"

namespace kiesel::models {

// The creep solid bond (MUSEN's ModelSBCreep): the elastic-perfectly-plastic
// bond (elastic_perfectly_plastic.hpp) whose plastic parts also grow at
// Norton's power law of the stress (secondary creep):
//   d(eps_p)/dt = A |sigma|^m sign(sigma),   d|xi_p|/dt = L0 A tau^m
// (the shear strain rate A tau^m times the length, along xi - xi_p), with
// sigma and tau in Pa, so A is in 1/(s Pa^m) (MUSEN labels it "[-]") and m
// is dimensionless. Each step, after the yield, the stresses relax by one
// explicit step of that rate, dt A |sigma|^m, and the forces are those of
// the relaxed state. The bond breaks by strain as the EPP bond, and where
// `breakage` is not none also by stress (bond_breakage.hpp, on the actual
// stresses; MUSEN's FRACTURE_BY_STRESS is the combined criterion).
//
// Where this differs from MUSEN, which looks wrong:
//   - an explicit creep step longer than the stress's relaxation time lets
//     the creep overshoot: MUSEN multiplies the overlap by
//     1 - dt A tau^m L0 / |xi|, which turns negative and reverses the shear
//     force, and its normal creep likewise pushes the stress past zero.
//     Here one step relaxes a stress at most to zero, never beyond
//     (the law is then unresolved, the user's dt too long for A, but stable);
//   - MUSEN applies the normal creep after it has computed the normal force
//     (it acts from the next step) and the tangential creep before the
//     tangential force; here both act in the step that computes them;
//   - MUSEN's stress criterion takes the normal stress as compressive
//     wherever the strain is <= 0; with plastic strain the stress's sign can
//     differ from the strain's, and here it is the stress's.
struct CreepBond {
    static constexpr const char* kName = "creep";

    struct Params {
        ElasticPerfectlyPlasticBond::Params plastic;  // E, G, Y, yield ratio, tangential yield, fracture strains
        real creep_coefficient = 0;                   // 1/(s Pa^m), A
        real creep_exponent = 1;                      // -, m
        real normal_strength = 0;                     // Pa, sigma_max (breakage on)
        real tangential_strength = 0;                 // Pa, tau_max (breakage on)
        BondBreakage breakage = BondBreakage::None;
    };

    using State = BondState;

    KIESEL_HDI static BondForce evaluate(const Params& p, const BondInputs& in, State& s) {
        if (s.broken) return {};
        const BondGeometry& g = in.geometry;
        const ElasticPerfectlyPlasticBond::Params& e = p.plastic;
        ElasticPerfectlyPlasticBond::Load l = ElasticPerfectlyPlasticBond::load(e, in, s);
        l.sigma = creep_normal(p, e.youngs_modulus, l.sigma, l.strain, in.dt, s);
        l.xi_e = creep_tangential(p, e.shear_modulus, g.initial_length, l.xi_e, in.dt, s);
        bool breaks = breaks_by_strain(l.strain, e.fracture_strain_tension, e.fracture_strain_compression);
        if (!breaks && p.breakage != BondBreakage::None) {
            const Vec3 f_t = (-e.shear_modulus * g.area / g.initial_length) * l.xi_e;
            breaks = bond_breaks(p.breakage, p.normal_strength, p.tangential_strength, g, l.sigma / e.youngs_modulus,
                                 l.sigma * g.area, f_t, s);
        }
        return plastic_bond_force(e.shear_modulus, g, in.kinematics, s, l.strain, l.sigma, l.xi_e, breaks);
    }

    // One explicit creep step of the normal stress sigma (Pa); returns the
    // relaxed stress and moves eps_p. Relaxes at most to zero.
    KIESEL_HDI static real creep_normal(const Params& p, real youngs_modulus, real sigma, real strain, real dt,
                                        BondState& s) {
        if (sigma == 0) return sigma;
        const real size = fabs(sigma);
        const real creep = dt * p.creep_coefficient * pow(size, p.creep_exponent);
        if (creep * youngs_modulus >= size) {
            s.normal_plastic_strain = strain;
            return 0;
        }
        const real sign = sigma > 0 ? real(1) : real(-1);
        s.normal_plastic_strain += sign * creep;
        return sigma - sign * youngs_modulus * creep;
    }

    // One explicit creep step of the shear: |xi_e| shrinks by L0 dt A tau^m,
    // at most to zero. Returns the elastic tangential displacement afterwards.
    KIESEL_HDI static Vec3 creep_tangential(const Params& p, real shear_modulus, real initial_length, const Vec3& xi_e,
                                            real dt, BondState& s) {
        const real size = norm(xi_e);
        if (size == 0) return xi_e;
        const real tau = shear_modulus * size / initial_length;
        const real creep = initial_length * dt * p.creep_coefficient * pow(tau, p.creep_exponent);
        const Vec3 relaxed = creep >= size ? Vec3{} : xi_e * (1 - creep / size);
        set_elastic_tangential(s, relaxed);
        return relaxed;
    }
};

}  // namespace kiesel::models

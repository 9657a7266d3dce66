#pragma once
#include <cmath>

#include "kiesel/models/sb/bond_force.hpp"
#include "kiesel/models/sb/bond_geometry.hpp"
#include "kiesel/models/sb/bond_kinematics.hpp"
#include "kiesel/models/sb/bond_state.hpp"
#include "kiesel/models/sb/elastic.hpp"

namespace kiesel::models {

// The pieces the plastic bond laws share (linear_plastic.hpp,
// elastic_perfectly_plastic.hpp, creep.hpp, weakening.hpp). Each of them
// runs the elastic bond's update first (elastic_bond_load: turning, total
// strain, incremental shear and moments) and then moves plastic parts:
//   - the normal stress is sigma = E (eps - eps_p), eps_p the state's
//     normal_plastic_strain (signed like the strain, tension > 0);
//   - the tangential force is F_t = -(G A / L0) (xi - xi_p), xi_p the
//     state's tangential_plastic, which turns with the bond like xi
//     (rotate_bond_state). MUSEN shortens its stored overlap instead and
//     forgets the slip; keeping xi whole and the slip apart is the same force
//     and lets results show how far a bond has slipped.
// The moments stay elastic in every one of these models (as MUSEN).

// The elastic part of the tangential displacement, xi - xi_p (m).
KIESEL_HDI Vec3 elastic_tangential(const BondState& s) { return s.tangential_displacement - s.tangential_plastic; }

// Sets the slip so that the elastic tangential displacement becomes xi_e
// (the total xi stays).
KIESEL_HDI void set_elastic_tangential(BondState& s, const Vec3& xi_e) {
    s.tangential_plastic = s.tangential_displacement - xi_e;
}

// Perfect plasticity in the normal direction: the trial stress
// E (eps - eps_p) is held within [-yield_compression, yield_tension] (Pa,
// both >= 0) by moving eps_p, so that the stress sits on the limit it
// crossed:  eps_p = eps -+ Y / E. Returns the stress (Pa, tension > 0).
KIESEL_HDI real perfectly_plastic_normal(real youngs_modulus, real strain, real yield_tension, real yield_compression,
                                         BondState& s) {
    const real trial = youngs_modulus * (strain - s.normal_plastic_strain);
    if (trial > yield_tension) {
        s.normal_plastic_strain = strain - yield_tension / youngs_modulus;
        return yield_tension;
    }
    if (trial < -yield_compression) {
        s.normal_plastic_strain = strain + yield_compression / youngs_modulus;
        return -yield_compression;
    }
    return trial;
}

// The shear stress of an elastic tangential displacement, G |xi_e| / L0 (Pa).
KIESEL_HDI real tangential_stress(real shear_modulus, real initial_length, const Vec3& xi_e) {
    return shear_modulus * norm(xi_e) / initial_length;
}

// Perfect plasticity in shear: where G |xi_e| / L0 exceeds tau_y, the slip
// takes the excess so that the shear stress is tau_y, in the direction of
// xi_e. Returns the elastic tangential displacement afterwards.
KIESEL_HDI Vec3 perfectly_plastic_tangential(real shear_modulus, real initial_length, real yield_shear, BondState& s) {
    Vec3 xi_e = elastic_tangential(s);
    const real tau = tangential_stress(shear_modulus, initial_length, xi_e);
    if (tau > yield_shear) {
        xi_e = xi_e * (yield_shear / tau);
        set_elastic_tangential(s, xi_e);
    }
    return xi_e;
}

// Fracture by strain (MUSEN's plastic bonds): eps > eps_t or eps < -eps_c;
// a limit of 0 is off.
KIESEL_HDI bool breaks_by_strain(real strain, real fracture_tension, real fracture_compression) {
    return (fracture_tension > 0 && strain > fracture_tension) ||
           (fracture_compression > 0 && strain < -fracture_compression);
}

// The forces on the pair of a plastic bond with normal stress sigma and
// elastic tangential displacement xi_e, or none where it broke in this step
// (it then gets broken = 1). normal_force = sigma A and strain are set
// either way.
KIESEL_HDI BondForce plastic_bond_force(real shear_modulus, const BondGeometry& g, const BondKinematics& k,
                                        BondState& s, real strain, real sigma, const Vec3& xi_e, bool breaks) {
    BondForce out;
    if (breaks) {
        s.broken = 1;
        out.broke = 1;
    } else {
        const Vec3 f_t = (-shear_modulus * g.area / g.initial_length) * xi_e;
        out = bond_force_on_pair(k, s, (-sigma * g.area) * k.axis + f_t);
    }
    out.normal_force = sigma * g.area;
    out.strain = strain;
    return out;
}

}  // namespace kiesel::models

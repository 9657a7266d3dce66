#pragma once
#include <cmath>

#include "kiesel/models/sb/bond_breakage.hpp"
#include "kiesel/models/sb/bond_force.hpp"
#include "kiesel/models/sb/bond_geometry.hpp"
#include "kiesel/models/sb/bond_inputs.hpp"
#include "kiesel/models/sb/bond_kinematics.hpp"
#include "kiesel/models/sb/bond_state.hpp"

namespace kiesel::models {

// The elastic solid bond (MUSEN's ModelSBElastic; the parallel bond of
// Potyondy & Cundall 2004 without its contact part). A cylinder of Young's
// modulus E and shear modulus G, per unit area a normal stiffness E / L0 and
// a shear stiffness G / L0:
//   F_n = -E A (L - L0) / L0 n                     (total strain: no drift)
//   xi  <- R xi + v_t dt,        F_t = -(G A / L0) xi
//   M_o <- R M_o - (G J / L0) w_o dt               (torsion, w_o along n)
//   M_b <- R M_b - (E I / L0) w_b dt               (bending, w_b normal to n)
// R turns the stored vectors with the bond (bond_kinematics.hpp). On i:
// F = F_n + F_t, T_i = M_o + M_b - half x F; on j: -F, T_j = -M_o - M_b - half x F.
// The stresses are checked after the update (bond_breakage.hpp);
// a bond that breaks gets broken = 1 and exerts nothing from that step on,
// as MUSEN's (its GPU kernel skips the forces of the step in which the bond
// breaks; its CPU path applies only active bonds). Strengths must be > 0
// where breakage is on.
// The elastic part shared by the elastic bond and the laws built on it
// (Kelvin, ...): turns the state with the bond, advances the incremental
// tangential displacement and moments by this step's motion, and returns the
// strain, the signed normal force (> 0 in tension) and the tangential force
// on i.
struct ElasticBondLoad {
    real strain = 0;   // -, (L - L0) / L0
    real tension = 0;  // N, E A strain: the normal force on i is -tension n
    Vec3 f_t;          // N, -(G A / L0) xi, on i
};

KIESEL_HDI ElasticBondLoad elastic_bond_load(real youngs_modulus, real shear_modulus, const BondGeometry& g,
                                             const BondKinematics& k, BondState& s, real dt) {
    rotate_bond_state(s, k);
    const real inv_l0 = 1 / g.initial_length;
    ElasticBondLoad l;
    l.strain = (k.length - g.initial_length) * inv_l0;
    l.tension = youngs_modulus * g.area * l.strain;
    s.tangential_displacement += k.tangential_velocity * dt;
    s.torsion_moment -= (shear_modulus * g.polar_inertia * inv_l0 * dt) * k.torsion_rate;
    s.bending_moment -= (youngs_modulus * g.inertia * inv_l0 * dt) * k.bending_rate;
    l.f_t = (-shear_modulus * g.area * inv_l0) * s.tangential_displacement;
    return l;
}

// The forces and torques on both particles from the bond's force f on i
// (acting at the middle) and its stored moments.
KIESEL_HDI BondForce bond_force_on_pair(const BondKinematics& k, const BondState& s, const Vec3& f) {
    BondForce out;
    const Vec3 m = s.torsion_moment + s.bending_moment;
    const Vec3 arm = cross(k.half, f);
    out.force_i = f;
    out.torque_i = m - arm;
    out.torque_j = -m - arm;
    return out;
}

struct ElasticBond {
    static constexpr const char* kName = "elastic";

    struct Params {
        real youngs_modulus = 0;       // Pa, E of the bond material
        real shear_modulus = 0;        // Pa, G = E / (2 (1 + nu))
        real normal_strength = 0;      // Pa, sigma_max
        real tangential_strength = 0;  // Pa, tau_max
        BondBreakage breakage = BondBreakage::Combined;
    };

    using State = BondState;

    KIESEL_HDI static BondForce evaluate(const Params& p, const BondInputs& in, State& s) {
        if (s.broken) return {};
        const BondGeometry& g = in.geometry;
        const BondKinematics& k = in.kinematics;
        const ElasticBondLoad l = elastic_bond_load(p.youngs_modulus, p.shear_modulus, g, k, s, in.dt);
        BondForce out;
        if (bond_breaks(p.breakage, p.normal_strength, p.tangential_strength, g, l.strain, l.tension, l.f_t, s)) {
            s.broken = 1;
            out.broke = 1;
        } else {
            out = bond_force_on_pair(k, s, -l.tension * k.axis + l.f_t);
        }
        out.normal_force = l.tension;
        out.strain = l.strain;
        return out;
    }
};

}  // namespace kiesel::models

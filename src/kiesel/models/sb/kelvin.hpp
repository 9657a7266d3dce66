#pragma once
#include <cmath>

#include "kiesel/models/sb/bond_breakage.hpp"
#include "kiesel/models/sb/bond_force.hpp"
#include "kiesel/models/sb/bond_geometry.hpp"
#include "kiesel/models/sb/bond_inputs.hpp"
#include "kiesel/models/sb/bond_kinematics.hpp"
#include "kiesel/models/sb/bond_state.hpp"
#include "kiesel/models/sb/elastic.hpp"

namespace kiesel::models {

// The Kelvin (Kelvin-Voigt) solid bond (MUSEN's ModelSBKelvin): the elastic
// bond (elastic.hpp) with a dashpot in parallel in the normal and the
// tangential direction, for a bond material of viscosity eta:
//   sigma = E eps + eta d(eps)/dt, tau = G gamma + eta d(gamma)/dt, so on i
//   F_n,d = -(eta A / L0) v_n,  F_t,d = -(eta A / L0) v_t,
// each capped at `damping_cap` times the size of its elastic part
// (MUSEN's MAX_DAMP_RATIO; 0: no cap). Moments are not damped (as MUSEN).
// No cap by default, unlike MUSEN's 1: a cap removes the damping where the
// spring is unstretched, where the bond moves fastest.
// The normal oscillation of a bond between masses m_i, m_j has
// k = E A / L0, c = eta A / L0, damping ratio zeta = c / (2 sqrt(k m*)),
// m* = m_i m_j / (m_i + m_j): eta = 2 zeta sqrt(E L0 m* / A) gives zeta.
// Breakage (bond_breakage.hpp) is checked on the elastic parts, as MUSEN's.
//
// Where this differs from MUSEN, whose formulas look wrong:
//   - MUSEN's dashpots are F_n,d = -mu v_n A E |eps| and
//     F_t,d = -mu v_t |F_t,el|, with mu the bond material's dynamic
//     viscosity in Pa s: both come out in Pa s m/s N = N^2/m, not in N,
//     and both vanish where the spring is unstretched, so the bond is
//     undamped exactly where it moves fastest. Kelvin-Voigt's dashpot is the
//     viscous stress eta times the strain rate (v / L0) over the area.
//   - MUSEN applies the moment of the elastic tangential force only about the
//     particle centres (UnsymMoment), not that of the damping force, so a
//     damped bond in shear creates angular momentum; here the arm term uses
//     the whole force.
// The same viscosity eta serves shear and extension (MUSEN also has one);
// a Newtonian material's extensional viscosity would be 3 eta (Trouton).
struct KelvinBond {
    static constexpr const char* kName = "kelvin";

    struct Params {
        real youngs_modulus = 0;       // Pa, E of the bond material
        real shear_modulus = 0;        // Pa, G = E / (2 (1 + nu))
        real normal_strength = 0;      // Pa, sigma_max
        real tangential_strength = 0;  // Pa, tau_max
        real viscosity = 0;            // Pa s, eta
        real damping_cap = 0;          // -, largest |F_d| / |F_el| per direction; 0: no cap (MUSEN's default: 1)
        BondBreakage breakage = BondBreakage::Combined;
    };

    using State = BondState;

    KIESEL_HDI static BondForce evaluate(const Params& p, const BondInputs& in, State& s) {
        if (s.broken) return {};
        const BondGeometry& g = in.geometry;
        const BondKinematics& k = in.kinematics;
        const ElasticBondLoad l = elastic_bond_load(p.youngs_modulus, p.shear_modulus, g, k, s, in.dt);
        BondForce out;
        out.normal_force = l.tension;
        out.strain = l.strain;
        if (bond_breaks(p.breakage, p.normal_strength, p.tangential_strength, g, l.strain, l.tension, l.f_t, s)) {
            s.broken = 1;
            out.broke = 1;
            return out;
        }
        const real c = p.viscosity * g.area / g.initial_length;
        const Vec3 f_n_el = -l.tension * k.axis;
        const Vec3 f_n_d = capped(-c * k.normal_velocity, fabs(l.tension), p.damping_cap);
        const Vec3 f_t_d = capped(-c * k.tangential_velocity, norm(l.f_t), p.damping_cap);
        out = bond_force_on_pair(k, s, f_n_el + f_n_d + l.f_t + f_t_d);
        out.normal_force = l.tension - dot(f_n_d, k.axis);
        out.strain = l.strain;
        return out;
    }

    // The damping force f shortened to cap times the elastic force's size.
    KIESEL_HDI static Vec3 capped(const Vec3& f, real elastic, real cap) {
        if (cap <= 0) return f;
        const real limit = cap * elastic;
        const real size = norm(f);
        return size > limit ? f * (limit / size) : f;
    }
};

}  // namespace kiesel::models

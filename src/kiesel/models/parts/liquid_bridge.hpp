#pragma once
#include <cmath>

#include "kiesel/core/constants.hpp"
#include "kiesel/core/hd.hpp"
#include "kiesel/core/real.hpp"

namespace kiesel::models {

// The pendular liquid bridge of fixed volume V between two spheres of
// effective radius R* (or a sphere and a plane, R* = R), shared by the
// contact model hertz_mindlin_liquid (pp/hertz_mindlin_liquid.hpp) and the
// liquid bond (lb/liquid_bond.hpp), so that the two cannot drift apart.
// Each function keeps the exact expression (and so the rounding) the contact
// model had before it was split out.

// Capillary (meniscus) force of Rabinovich et al. (2005), attractive, >= 0
// for cos(theta) >= 0, at the surface gap s >= 0 (the callers pass
// max(gap, 0): the force is capped at its contact value while the spheres
// touch):
//   F_cap = 4 pi R* gamma cos(theta) (1 - s / sqrt(s^2 + V / (pi R*)))
KIESEL_HDI real liquid_bridge_capillary_force(real r_eff, real surface_tension, real cos_contact_angle, real volume,
                                              real s) {
    return 4 * kPi * r_eff * surface_tension * cos_contact_angle * (1 - s / sqrt(s * s + volume / (kPi * r_eff)));
}

// Normal viscous force of the Reynolds squeeze film, 6 pi eta R*^2 v_n / h,
// along v_n (the caller subtracts it: it opposes the motion); h is the film
// thickness max(gap, h_min).
KIESEL_HDI real liquid_bridge_normal_viscous_force(real viscosity, real r_eff, real film, real v_n) {
    return 6 * kPi * viscosity * r_eff * r_eff / film * v_n;
}

// Tangential drag coefficient of Goldman, Cox & Brenner (1967),
// 6 pi eta R* (8/15 ln(R*/h) + 0.9588), in N s/m: F_vt = -coefficient v_t.
// The bracket turns negative only for films thicker than ~6 R*, where the
// tangential drag is no longer a thin-film effect; it is clipped at 0.
KIESEL_HDI real liquid_bridge_tangential_viscous_coefficient(real viscosity, real r_eff, real film) {
    real bracket = (8.0 / 15.0) * log(r_eff / film) + 0.9588;
    if (bracket < 0) bracket = 0;
    return 6 * kPi * viscosity * r_eff * bracket;
}

// Rupture distance of Lian, Thornton & Adams (1993), s_r = (1 + theta/2)
// V^(1/3), theta in rad: a bridge stretched to a gap beyond it breaks.
KIESEL_HDI real liquid_bridge_rupture_distance(real contact_angle, real volume) {
    return (1 + 0.5 * contact_angle) * cbrt(volume);
}

}  // namespace kiesel::models

#pragma once
#include <cmath>
#include <cstdint>

#include "kiesel/models/sb/bond_geometry.hpp"
#include "kiesel/models/sb/bond_state.hpp"

namespace kiesel::models {

// Which breakage criterion a bond law applies (MUSEN's CONSIDER_BREAKAGE:
// 0 none, 1 "Crit_1", 2 "Crit_2"), with the stresses of the bond cylinder
// sigma_n = F_n / A (signed, tension > 0), sigma_b = |M_b| d / (2 I),
// tau_t = |F_t| / A, tau_o = |M_o| d / (4 I) = |M_o| d / (2 J):
//   Combined: sigma_n + sigma_b >= sigma_max or tau_t + tau_o >= tau_max
//     (the largest stresses at the cylinder's surface, Potyondy & Cundall 2004;
//     sigma_n < 0 in compression lowers the fibre stress of bending);
//   Separate: sigma_n >= sigma_max, or sigma_b >= sigma_max while the bond is
//     stretched (strain > 0), or tau_t >= tau_max, or tau_o >= tau_max: each
//     part against the strength alone, as MUSEN's alternative criterion;
//     a compressed bond cannot break in bending (MUSEN's choice, kept).
enum class BondBreakage : std::uint8_t { None = 0, Combined = 1, Separate = 2 };

// The criterion on a bond's updated state. `tension` is the signed normal
// force (N, > 0 when stretched), f_t the tangential force (N); the moments
// are the state's.
KIESEL_HDI bool bond_breaks(BondBreakage breakage, real sigma_max, real tau_max, const BondGeometry& g, real strain,
                            real tension, const Vec3& f_t, const BondState& s) {
    if (breakage == BondBreakage::None) return false;
    const real sigma_n = tension / g.area;
    const real sigma_b = norm(s.bending_moment) * g.diameter / (2 * g.inertia);
    const real tau_t = norm(f_t) / g.area;
    const real tau_o = norm(s.torsion_moment) * g.diameter / (4 * g.inertia);
    if (breakage == BondBreakage::Combined) return sigma_n + sigma_b >= sigma_max || tau_t + tau_o >= tau_max;
    return sigma_n >= sigma_max || (sigma_b >= sigma_max && strain > 0) || tau_t >= tau_max || tau_o >= tau_max;
}

}  // namespace kiesel::models

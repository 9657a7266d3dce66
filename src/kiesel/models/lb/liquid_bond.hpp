#pragma once
#include <cmath>

#include "kiesel/core/vec3.hpp"
#include "kiesel/models/lb/liquid_bond_state.hpp"
#include "kiesel/models/parts/liquid_bridge.hpp"
#include "kiesel/models/sb/bond_force.hpp"
#include "kiesel/models/sb/bond_kinematics.hpp"

namespace kiesel::models {

// The capillary-viscous liquid bond (what MUSEN's ModelLBCapilarViscous is
// named for; its body there is empty): a pendular bridge of liquid volume V
// (per bond, in LiquidBondState) between particles i and j of radii R_i, R_j,
// with the bridge laws of the contact model hertz_mindlin_liquid
// (parts/liquid_bridge.hpp, the same functions), at the surface gap
// g = L - R_i - R_j, R* = R_i R_j / (R_i + R_j), s = max(g, 0),
// h = max(g, h_min):
//   F_cap = 4 pi R* gamma cos(theta) (1 - s / sqrt(s^2 + V / (pi R*)))   attractive (Rabinovich et al. 2005)
//   F_vn  = 6 pi eta R*^2 v_n / h                                        against the normal motion (Reynolds)
//   F_vt  = 6 pi eta R* (8/15 ln(R*/h) + 0.9588) v_t                     against the sliding (Goldman, Cox & Brenner)
// It ruptures when g > s_r = (1 + theta/2) V^(1/3) (Lian et al. 1993) and
// stays ruptured. It acts apart (g > 0) and in contact (g <= 0, where the
// capillary force keeps its contact value 4 pi R* gamma cos(theta) and the
// film its thickness h_min, as in the contact model); any contact force of
// the touching pair comes from the contact model on top.
//
// The bond's kinematics are those of the solid bonds (sb/bond_kinematics.hpp):
// n from j to i, the velocities of the particles' material points at the
// bond's middle. The force acts at the middle: the normal part, along the
// centre line, gives no torque; the tangential part gives -half x F_t on
// both particles (sb/bond_force.hpp). For equal radii the middle is the
// contact model's contact point; for unequal ones the contact model takes
// the sliding velocity at its own contact point, so their tangential forces
// differ by the spin terms there (their normal and capillary forces agree).
struct LiquidBond {
    static constexpr const char* kName = "capillary_viscous";

    struct Params {
        real surface_tension = 0;    // N/m, gamma
        real contact_angle = 0;      // rad, theta (rupture distance)
        real cos_contact_angle = 1;  // -, cos(theta)
        real viscosity = 0;          // Pa s, eta; 0: no viscous forces
        real min_gap = 0;            // m, h_min: smallest film thickness of the viscous terms (> 0)
    };

    using State = LiquidBondState;

    // The bond's forces for particles of radii radius_i, radius_j moving as
    // `k` says. BondForce::normal_force is > 0 where the bond pulls the pair
    // together (capillary attraction, or the film resisting separation);
    // `strain` stays 0 (a liquid bond has no rest length); `broke` is 1 in
    // the step the bridge ruptures.
    KIESEL_HDI static BondForce evaluate(const Params& p, real radius_i, real radius_j, const BondKinematics& k,
                                         State& s) {
        if (s.ruptured) return {};
        const real sum_r = radius_i + radius_j;
        const real gap = k.length - sum_r;
        BondForce out;
        if (gap > liquid_bridge_rupture_distance(p.contact_angle, s.volume)) {
            s.ruptured = 1;
            out.broke = 1;
            return out;
        }
        const real r = radius_i * radius_j / sum_r;
        const real cap_gap = gap > 0 ? gap : 0;
        const real f_cap = liquid_bridge_capillary_force(r, p.surface_tension, p.cos_contact_angle, s.volume, cap_gap);
        const real film = gap > p.min_gap ? gap : p.min_gap;
        const real v_n = dot(k.normal_velocity, k.axis);
        const real f_vn = liquid_bridge_normal_viscous_force(p.viscosity, r, film, v_n);
        const Vec3 f_t = -liquid_bridge_tangential_viscous_coefficient(p.viscosity, r, film) * k.tangential_velocity;
        const real f_n = -f_cap - f_vn;
        out.force_i = f_n * k.axis + f_t;
        out.torque_i = -cross(k.half, f_t);
        out.torque_j = out.torque_i;
        out.normal_force = -f_n;
        return out;
    }
};

// Params from the liquid's surface tension gamma (N/m), contact angle theta
// (rad), viscosity eta (Pa s) and the smallest film thickness h_min (m).
KIESEL_HDI LiquidBond::Params make_liquid_bond_params(real surface_tension, real contact_angle, real viscosity,
                                                      real min_gap) {
    LiquidBond::Params p;
    p.surface_tension = surface_tension;
    p.contact_angle = contact_angle;
    p.cos_contact_angle = cos(contact_angle);
    p.viscosity = viscosity;
    p.min_gap = min_gap;
    return p;
}

}  // namespace kiesel::models

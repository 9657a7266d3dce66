#pragma once
#include <cmath>

#include "kiesel/core/constants.hpp"
#include "kiesel/models/parts/liquid_bridge.hpp"
#include "kiesel/models/pp/hertz_mindlin.hpp"

namespace kiesel::models {

// Hertz-Mindlin contact of two wet particles: the dry contact of
// HertzMindlin plus a pendular liquid bridge of fixed volume V that forms
// when the particles touch and ruptures when their gap s exceeds the
// rupture distance of Lian et al. (1993), s_r = (1 + theta/2) V^(1/3):
//   F_cap = 4 pi R* gamma cos(theta) (1 - s / sqrt(s^2 + V / (pi R*)))      attractive
//   F_vn  = 6 pi eta R*^2 v_n / h                                          (Reynolds squeeze film)
//   F_vt  = 6 pi eta R* (8/15 ln(R*/h) + 0.9588) v_t                       (Goldman, Cox & Brenner)
// with s = max(gap, 0) and h = max(gap, h_min). F_cap is the meniscus
// (Laplace pressure) force of Rabinovich et al. (2005) for two spheres, or a
// sphere and a plane with R* = R: at contact it is the classical
// 4 pi R* gamma cos(theta), and it falls off over the length sqrt(V/(pi R*)).
// The viscous forces oppose the relative motion; their gap is held at h_min
// while the particles touch, where the film would otherwise vanish. The
// Coulomb limit of the dry part uses the elastic normal force only.
//
// Bridges form on contact only: a pair that enters contact range apart has
// no bridge (the drivers zero the history then). The contact spheres must
// reach beyond the rupture distance, or a bridge ends early when the pair
// leaves contact range: contact_radius >= radius + s_r / 2 for two particles
// and >= radius + s_r against a wall.
// The bridge's formulas are in parts/liquid_bridge.hpp, shared with the
// liquid bond (lb/liquid_bond.hpp).
struct HertzMindlinLiquid {
    static constexpr const char* kName = "hertz_mindlin_liquid";

    struct Params {
        HertzMindlin::Params solid;  // the dry contact
        real bridge_volume = 0;      // m^3, liquid volume V of one bridge
        real surface_tension = 0;    // N/m, gamma
        real cos_contact_angle = 1;  // -, cos(theta)
        real rupture_distance = 0;   // m, (1 + theta/2) V^(1/3), theta in rad
        real viscosity = 0;          // Pa s, eta
        real min_gap = 0;            // m, h_min: smallest film thickness of the viscous terms (> 0)
    };

    // Tangential spring of the dry contact; aux = 1 while a bridge exists.
    using History = PairHistory;

    KIESEL_HDI static ContactForce evaluate(const Params& p, const ContactState& c, History& h, real dt) {
        ContactForce out = HertzMindlin::evaluate(p.solid, c, h, dt);
        const real gap = -c.overlap;
        if (c.overlap > 0)
            h.aux = 1;  // touching: a bridge forms (or persists)
        else if (gap > p.rupture_distance)
            h.aux = 0;  // ruptured; forms again only on the next contact
        if (h.aux == 0) return out;

        const Vec3& n = c.normal;
        const real r = c.r_eff;
        const real s = gap > 0 ? gap : 0;
        const real f_cap = liquid_bridge_capillary_force(r, p.surface_tension, p.cos_contact_angle, p.bridge_volume, s);

        const real film = gap > p.min_gap ? gap : p.min_gap;
        const real v_n = dot(c.rel_velocity, n);
        const Vec3 v_t = c.rel_velocity - v_n * n;
        const real f_vn = liquid_bridge_normal_viscous_force(p.viscosity, r, film, v_n);
        const Vec3 f_vt = liquid_bridge_tangential_viscous_coefficient(p.viscosity, r, film) * v_t;

        const real f_n = -f_cap - f_vn;
        out.force += f_n * n - f_vt;
        out.normal_force += f_n;
        return out;
    }
};

}  // namespace kiesel::models

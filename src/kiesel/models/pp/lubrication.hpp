#pragma once
#include <cmath>

#include "kiesel/core/constants.hpp"
#include "kiesel/models/contact_state.hpp"

namespace kiesel::models {

// Hydrodynamic lubrication between two spheres in a viscous fluid (additive),
// with the leading resistance functions of Jeffrey & Onishi (1984) as Cheal
// & Ness (2018) use them. For spheres of radii a_i, a_j at surface gap h,
// xi = 2h / (a_i + a_j), L = ln(1/xi):
//   F = -eta [X v_n n + Y v_t]
//   X = 6 pi [R*^2 / h + a_i a_j (a_i^2 + 7 a_i a_j + a_j^2) / (5 (a_i + a_j)^3) L]   (squeeze)
//   Y = 6 pi (4/15) a_i a_j (2 a_i^2 + a_i a_j + 2 a_j^2) / (a_i + a_j)^3 L           (shear)
// (Jeffrey & Onishi's X11A, Y11A written symmetrically in i and j, so the pair
// obeys Newton's third law exactly), v the contact-point relative velocity.
// h is held at h_min below it (and while the particles touch): the 1/h
// singularity would stop any contact, and the film's real thickness is set
// by roughness there. Beyond h_max the force is zero: far apart, the
// particles feel the bulk fluid, not a film. The jump at h_max does no work
// (the force is dissipative), so it cannot add energy.
//
// Acts only within contact range: contact_radius >= radius + h_max / 2.
struct Lubrication {
    static constexpr const char* kName = "lubrication";

    struct Params {
        real viscosity = 0;  // Pa s, eta
        real min_gap = 0;    // m, h_min (> 0)
        real max_gap = 0;    // m, h_max: outer cutoff
    };

    // Scalar resistances X, Y [m] (force = -eta (X v_n n + Y v_t)) at gap h.
    KIESEL_HDI static void resistances(real ai, real aj, real h, real& x, real& y) {
        const real sum = ai + aj;
        const real r_eff = ai * aj / sum;
        real l = log(sum / (2 * h));
        if (l < 0) l = 0;  // only for h > (a_i + a_j) / 2, far outside the thin-film regime
        const real sum3 = sum * sum * sum;
        x = 6 * kPi * (r_eff * r_eff / h + ai * aj * (ai * ai + 7 * ai * aj + aj * aj) / (5 * sum3) * l);
        y = 6 * kPi * (4.0 / 15.0) * ai * aj * (2 * ai * ai + ai * aj + 2 * aj * aj) / sum3 * l;
    }

    KIESEL_HDI static ContactForce evaluate(const Params& p, const ContactState& c, real /*dt*/) {
        const real gap = -c.overlap;
        if (gap > p.max_gap || c.radius_j <= 0) return {};
        const real h = gap > p.min_gap ? gap : p.min_gap;
        real x, y;
        resistances(c.radius_i, c.radius_j, h, x, y);
        const Vec3& n = c.normal;
        const real v_n = dot(c.rel_velocity, n);
        const Vec3 v_t = c.rel_velocity - v_n * n;
        ContactForce out;
        out.normal_force = -p.viscosity * x * v_n;
        out.force = out.normal_force * n - (p.viscosity * y) * v_t;
        return out;
    }
};

}  // namespace kiesel::models

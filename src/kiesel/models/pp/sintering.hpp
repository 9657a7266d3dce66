#pragma once
#include <cmath>

#include "kiesel/core/constants.hpp"
#include "kiesel/models/contact_state.hpp"

namespace kiesel::models {

// Viscous sintering of two particles by grain-boundary diffusion, after
// Bouvard & McMeeking (1996) as MUSEN's ModelPPSintering writes it: a
// constant sintering (driving) force pulls the particles together, resisted
// by a viscous force of the neck, whose radius a grows with the overlap d:
//   a^2 = 4 R* d
//   F_s = (9/4) pi R* gamma_s                      (attractive)
//   F_n = -(pi a^4 / (8 Delta)) v_n
//   F_t = -eta (pi a^2 (2 R*)^2 / (8 Delta)) v_t
// with Delta = Omega delta_b D_b / (k T) [m^5/(N s)] the grain-boundary
// diffusion parameter, gamma_s the surface energy and eta a dimensionless
// tangential viscosity factor. For two equal spheres without inertia this
// gives d^2 dd/dt = (9/8) gamma_s Delta / R*, the neck law
//   d^3 - d0^3 = (27/8) (gamma_s Delta / R*) t.
// The viscous coefficients are very large: the explicit time step must stay
// below 2 m* / (pi a^4 / (8 Delta)) (mass scaling is the usual remedy).
// No force while the particles do not overlap.
struct Sintering {
    static constexpr const char* kName = "sintering";

    struct Params {
        real surface_energy = 0;     // J/m^2, gamma_s (mean of the two materials)
        real diffusion = 0;          // m^5/(N s), Delta
        real viscous_parameter = 0;  // -, eta (tangential)
    };

    using History = PairHistory;  // not used

    // The sintering force for diffusion parameter `delta_param`, shared with
    // SinteringTemperature. Requires c.overlap > 0.
    KIESEL_HDI static ContactForce neck_force(real surface_energy, real delta_param, real viscous_parameter,
                                              const ContactState& c) {
        const Vec3& n = c.normal;
        const real r = c.r_eff;
        const real a2 = 4 * r * c.overlap;
        const real v_n = dot(c.rel_velocity, n);
        const Vec3 v_t = c.rel_velocity - v_n * n;
        const real f_s = 2.25 * kPi * r * surface_energy;
        const real c_n = kPi * a2 * a2 / (8 * delta_param);
        const real c_t = viscous_parameter * kPi * a2 * (4 * r * r) / (8 * delta_param);
        ContactForce out;
        out.normal_force = -f_s - c_n * v_n;
        out.force = out.normal_force * n - c_t * v_t;
        return out;
    }

    KIESEL_HDI static ContactForce evaluate(const Params& p, const ContactState& c, History& h, real /*dt*/) {
        h.tangential = Vec3{};
        if (c.overlap <= 0) return {};
        return neck_force(p.surface_energy, p.diffusion, p.viscous_parameter, c);
    }
};

}  // namespace kiesel::models

#pragma once
#include <cmath>

#include "kiesel/models/contact_state.hpp"
#include "kiesel/models/parts/rolling_resistance.hpp"
#include "kiesel/models/parts/tangential_spring.hpp"
#include "kiesel/models/parts/tsuji_damping.hpp"

namespace kiesel::models {

// Johnson-Kendall-Roberts adhesive elastic contact with Hertz-Mindlin-style
// damping and tangential spring (MUSEN's ModelPPJKR / ModelPWJKR, with the
// JKR contact radius and the neck in tension added).
//
// With the work of adhesion w, the JKR contact radius a follows from the
// overlap d through
//   d = a^2 / R* - sqrt(2 pi w a / E*)
// and the elastic-adhesive normal force is
//   F_jkr = 4 E* a^3 / (3 R*) - sqrt(8 pi w E* a^3).
// The contact forms when the spheres touch (d > 0: the neck snaps in with
// F = -(8/9) F_c) and then holds into negative overlap down to
//   d_c = -3 a_c^2 / R*,  a_c^3 = pi w R*^2 / (8 E*)
// where the stable branch (d increasing with a) ends; there the neck breaks
// and the force drops from -(5/9) F_c to 0. Under displacement control the
// largest pull is F_c = (3/2) pi w R* at a^3 = 9 pi w R*^2 / (8 E*).
// MUSEN uses the Hertz radius sqrt(R* d) instead of a and has no tension
// branch; here a solves the JKR relation (Newton's method from above on the
// convex d(a), converged to machine precision).
//
// Damping and tangential force as hertz_mindlin with the JKR radius:
//   S_n = 2 E* a, F_n = F_jkr + 2 sqrt(5/6) beta v_n sqrt(S_n m*)
//   S_t = 8 G* a, F_t = -S_t xi + 2 sqrt(5/6) beta sqrt(S_t m*) v_t
//   |F_t| <= mu_s (F_jkr + 2 F_c)   (Thornton & Yin 1991: the load that
//                                    presses the surfaces together includes the adhesion)
//   |M_r| <= mu_r (F_jkr + 2 F_c) R*
// (Coulomb's law on the whole F_t, spring and dashpot: tangential_spring.hpp;
// tangential_law musen adds the dashpot after the cap instead).
// History: the tangential spring xi [m]; aux = 1 while the neck exists
// (formed on touching), 0 before and after. The pair must stay within
// contact range down to d_c (contact_radius - radius >= |d_c| summed over
// the pair); a pair that leaves the range loses its neck there.
struct Jkr {
    static constexpr const char* kName = "jkr";

    struct Params {
        real e_star = 0;  // Pa, effective Young's modulus
        real g_star = 0;  // Pa, effective shear modulus
        real beta = 0;    // -, damping factor from the restitution coefficient (<= 0)
        real mu_s = 0;    // -, sliding friction
        real mu_r = 0;    // -, rolling friction
        real w = 0;       // J/m^2, work of adhesion of the pair
        TangentialLaw tangential_law = TangentialLaw::Coulomb;      // parts/tangential_spring.hpp
        RollingModel rolling_model = RollingModel::ConstantTorque;  // parts/rolling_resistance.hpp
        real rolling_damping = 0;                                   // -, eta_r of rolling_model epsd
    };

    using History = PairHistory;

    // Overlap at which the neck breaks (<= 0).
    KIESEL_HDI static real break_overlap(real w, real e_star, real r_eff) {
        const real a_c = cbrt(kPi * w * r_eff * r_eff / (8 * e_star));
        return -3 * a_c * a_c / r_eff;
    }

    // Contact radius on the stable branch for overlap d >= break_overlap.
    // g(a) = a^2/R - k sqrt(a) - d is convex and increasing right of a_c;
    // a0 = max(sqrt(2 R d+), (2 k R)^(2/3)) has g(a0) >= 0, so Newton's
    // iterates fall monotonically onto the root.
    KIESEL_HDI static real contact_radius(real d, real w, real e_star, real r_eff) {
        const real k = sqrt(2 * kPi * w / e_star);
        const real a_c = cbrt(kPi * w * r_eff * r_eff / (8 * e_star));
        const real a_hertz2 = d > 0 ? 2 * r_eff * d : 0;
        const real a_adh = cbrt(4 * k * k * r_eff * r_eff);
        real a = sqrt(a_hertz2) > a_adh ? sqrt(a_hertz2) : a_adh;
        if (a <= 0) return 0;
        for (int it = 0; it < 100; ++it) {
            const real sa = sqrt(a);
            const real g = a * a / r_eff - k * sa - d;
            const real dg = 2 * a / r_eff - 0.5 * k / sa;
            if (!(g > 0) || !(dg > 0)) break;  // on the root (or rounding past it)
            real next = a - g / dg;
            if (next < a_c) next = a_c;  // the stable branch ends at a_c
            if (!(next < a)) break;      // no more progress
            const bool done = a - next <= 1e-15 * a;
            a = next;
            if (done) break;
        }
        return a;
    }

    KIESEL_HDI static ContactForce evaluate(const Params& p, const ContactState& c, History& h, real dt) {
        const real r = c.r_eff;
        const bool touching = c.overlap > 0;
        if (!touching && (h.aux == 0 || c.overlap < break_overlap(p.w, p.e_star, r))) {
            // Approaching before the first touch, or the neck has broken.
            h.tangential = Vec3{};
            h.rolling = Vec3{};
            h.aux = 0;
            return {};
        }
        h.aux = 1;
        const real a = contact_radius(c.overlap, p.w, p.e_star, r);
        const real a3 = a * a * a;
        const real f_jkr = 4 * p.e_star * a3 / (3 * r) - sqrt(8 * kPi * p.w * p.e_star * a3);
        const real f_c = 1.5 * kPi * p.w * r;
        const real load = f_jkr + 2 * f_c;  // >= f_c >= 0 on the stable branch

        const Vec3& n = c.normal;
        const real s_n = 2 * p.e_star * a;
        const real s_t = 8 * p.g_star * a;
        const real v_n = dot(c.rel_velocity, n);
        const Vec3 v_t = c.rel_velocity - v_n * n;
        const real f_n = f_jkr + tsuji_normal_damping(p.beta, v_n, s_n, c.m_eff);

        Vec3 xi = h.tangential;
        const Vec3 f_t = tangential_spring_force(
            xi, n, v_t, s_t, p.mu_s * (load > 0 ? load : 0), dt,
            [&] { return tsuji_damping_coefficient(p.beta, s_t, c.m_eff); }, p.tangential_law);
        h.tangential = xi;

        ContactForce out;
        out.normal_force = f_n;
        out.force = f_n * n + f_t;
        out.rolling_torque = rolling_resistance_torque(p, load, s_n, c, f_t, h.rolling, dt, load > 0);
        return out;
    }
};

}  // namespace kiesel::models

#pragma once
#include <cmath>

#include "kiesel/models/contact_state.hpp"
#include "kiesel/models/parts/rolling_resistance.hpp"
#include "kiesel/models/parts/tangential_spring.hpp"
#include "kiesel/models/parts/tsuji_damping.hpp"

namespace kiesel::models {

// Popov's explicit approximation of the JKR force (Popov & Hess, Method of
// Dimensionality Reduction, 2015; MUSEN's ModelPPPopovJKR / ModelPWPopovJKR),
// which needs no contact radius to be solved for:
//   F_A = (3/2) pi w R*                          (JKR's largest pull)
//   d_A = (3 pi^2 w^2 R* / (64 E*^2))^(1/3)      (|overlap| at that pull)
//   F_popov = F_A (-1 + 0.12 (d / d_A + 1)^(5/3))
// (exact at d = -d_A, where it is -F_A, and within 1 % of JKR at d = 0.)
// The neck forms on touching (d > 0) and holds in tension while d >= -d_A;
// below, the formula has no meaning (its base turns negative) and the neck
// breaks. So this model drops JKR's last, unstable stretch from -d_A to
// -d_c = -2.08 d_A, where the JKR pull falls from F_A to (5/9) F_A: it
// releases the pair at the largest pull.
// Damping and tangential spring as hertz_mindlin, on the stiffnesses of the
// shifted overlap d + d_A (Kiesel's choice: MUSEN's sqrt(R* d) vanishes in
// tension, so the neck would have no stiffness and no damping there; this
// radius is positive until the neck breaks and tends to Hertz's for d >> d_A):
//   a = sqrt(R* (d + d_A)), S_n = 2 E* a, S_t = 8 G* a
//   F_n = F_popov + 2 sqrt(5/6) beta v_n sqrt(S_n m*)
//   F_t = -S_t xi + 2 sqrt(5/6) beta sqrt(S_t m*) v_t,  |F_t| <= mu_s (F_popov + 2 F_A)
//   |M_r| <= mu_r (F_popov + 2 F_A) R*   (Coulomb on the whole F_t: tangential_spring.hpp)
// History: xi [m]; aux = 1 while the neck exists. Needs contact range down
// to -d_A (contact_radius - radius >= d_A summed over the pair).
struct PopovJkr {
    static constexpr const char* kName = "popov_jkr";

    struct Params {
        real e_star = 0;                                            // Pa
        real g_star = 0;                                            // Pa
        real beta = 0;                                              // -, damping factor (<= 0)
        real mu_s = 0;                                              // -
        real mu_r = 0;                                              // -
        real w = 0;                                                 // J/m^2, work of adhesion of the pair (> 0)
        TangentialLaw tangential_law = TangentialLaw::Coulomb;      // parts/tangential_spring.hpp
        RollingModel rolling_model = RollingModel::ConstantTorque;  // parts/rolling_resistance.hpp
        real rolling_damping = 0;                                   // -, eta_r of rolling_model epsd
    };

    using History = PairHistory;

    KIESEL_HDI static real pull_off_overlap(real w, real e_star, real r_eff) {  // d_A > 0
        const real x = w / e_star;
        return cbrt(3 * kPi * kPi * x * x * r_eff / 64);
    }

    KIESEL_HDI static ContactForce evaluate(const Params& p, const ContactState& c, History& h, real dt) {
        const real r = c.r_eff;
        const real d_a = pull_off_overlap(p.w, p.e_star, r);
        if (c.overlap <= 0 && (h.aux == 0 || c.overlap < -d_a)) {
            h.tangential = Vec3{};
            h.rolling = Vec3{};
            h.aux = 0;
            return {};
        }
        h.aux = 1;
        const real f_a = 1.5 * kPi * p.w * r;
        const real x = c.overlap / d_a + 1;                        // >= 0
        const real f_popov = f_a * (-1 + 0.12 * x * cbrt(x * x));  // x^(5/3)
        const real load = f_popov + 2 * f_a;                       // >= f_a > 0

        const Vec3& n = c.normal;
        const real a = sqrt(r * (c.overlap + d_a));
        const real s_n = 2 * p.e_star * a;
        const real s_t = 8 * p.g_star * a;
        const real v_n = dot(c.rel_velocity, n);
        const Vec3 v_t = c.rel_velocity - v_n * n;
        const real f_n = f_popov + tsuji_normal_damping(p.beta, v_n, s_n, c.m_eff);

        Vec3 xi = h.tangential;
        const Vec3 f_t = tangential_spring_force(
            xi, n, v_t, s_t, p.mu_s * load, dt, [&] { return tsuji_damping_coefficient(p.beta, s_t, c.m_eff); },
            p.tangential_law);
        h.tangential = xi;

        ContactForce out;
        out.normal_force = f_n;
        out.force = f_n * n + f_t;
        out.rolling_torque = rolling_resistance_torque(p, load, s_n, c, f_t, h.rolling, dt);
        return out;
    }
};

}  // namespace kiesel::models

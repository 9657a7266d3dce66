#pragma once
#include <cmath>

#include "kiesel/models/contact_state.hpp"
#include "kiesel/models/parts/rolling_resistance.hpp"
#include "kiesel/models/parts/tangential_spring.hpp"
#include "kiesel/models/parts/tsuji_damping.hpp"

namespace kiesel::models {

// The normal part of Hertz-Mindlin for a pressed contact (overlap > 0): the stiffnesses, the
// tangential relative velocity, the elastic and the damped normal force. Lane generic
// (core/lanes.hpp), shared by HertzMindlin::evaluate and the CPU engine's SIMD pair pass.
template <class R, class V>
struct HertzMindlinLoad {
    R s_n, s_t;   // N/m, normal and tangential stiffness
    V v_t;        // m/s, tangential part of the contact-point relative velocity
    R f_elastic;  // N, (2/3) S_n d
    R f_n;        // N, with the Tsuji dashpot
};
template <class R, class V>
KIESEL_HDI HertzMindlinLoad<R, V> hertz_mindlin_load(R e_star, R g_star, R beta, const V& n, R overlap,
                                                     const V& rel_velocity, R r_eff, R m_eff) {
    const R sqrt_rd = sqrt(r_eff * overlap);
    HertzMindlinLoad<R, V> o;
    o.s_n = 2 * e_star * sqrt_rd;
    o.s_t = 8 * g_star * sqrt_rd;
    const R v_n = dot(rel_velocity, n);
    o.v_t = rel_velocity - v_n * n;
    o.f_elastic = (2.0 / 3.0) * o.s_n * overlap;
    o.f_n = o.f_elastic + tsuji_normal_damping(beta, v_n, o.s_n, m_eff);
    return o;
}

// Hertz-Mindlin (no-slip) contact with Tsuji-form viscous damping, as in
// MUSEN and Chung & Ooi (2011):
//   S_n = 2 E* sqrt(R* d),  F_n = (2/3) S_n d + 2 sqrt(5/6) beta v_n sqrt(S_n m*)
//   S_t = 8 G* sqrt(R* d),  F_t = -S_t xi + 2 sqrt(5/6) beta sqrt(S_t m*) v_t,  |F_t| <= mu_s F_el
//   |M_r| <= mu_r F_el R*                                      (rolling resistance, rolling_resistance.hpp)
// with F_el = (2/3) S_n d the elastic normal force: Coulomb's law on the
// whole tangential force, spring and dashpot (tangential_spring.hpp; MUSEN's
// law, which caps the spring alone at mu_s |F_n|, is tangential_law musen).
// with beta = ln e / sqrt(pi^2 + ln^2 e) (< 0), v_n, v_t the normal and
// tangential parts of the contact-point relative velocity, and xi the
// tangential displacement, kept as history, rotated into the current tangent
// plane each step. The normal force is not clipped at zero while d > 0, which
// is what makes the coefficient of restitution exactly e for every speed.
struct HertzMindlin {
    static constexpr const char* kName = "hertz_mindlin";

    // Per material pair; see make_hertz_mindlin_params.
    struct Params {
        real e_star = 0;  // Pa, effective Young's modulus
        real g_star = 0;  // Pa, effective shear modulus
        real beta = 0;    // -, damping factor from the restitution coefficient (<= 0)
        real mu_s = 0;    // -, sliding friction
        real mu_r = 0;    // -, rolling friction
        TangentialLaw tangential_law = TangentialLaw::Coulomb;      // parts/tangential_spring.hpp
        RollingModel rolling_model = RollingModel::ConstantTorque;  // parts/rolling_resistance.hpp
        real rolling_damping = 0;                                   // -, eta_r of rolling_model epsd
    };

    // Uses the tangential spring; not `aux`.
    using History = PairHistory;

    // Forced inline: the default model, worth its place in the contact loops.
    KIESEL_HD KIESEL_FORCEINLINE static ContactForce evaluate(const Params& p, const ContactState& c, History& h,
                                                              real dt) {
        if (c.overlap <= 0) {  // within contact range but apart: no force, no spring
            h.tangential = Vec3{};
            h.rolling = Vec3{};
            return {};
        }
        const Vec3& n = c.normal;
        const HertzMindlinLoad<real, Vec3> l =
            hertz_mindlin_load(p.e_star, p.g_star, p.beta, n, c.overlap, c.rel_velocity, c.r_eff, c.m_eff);
        const real f_n = l.f_n;
        const real load = friction_load(p.tangential_law, l.f_elastic, f_n);
        const real s_t = l.s_t, s_n = l.s_n;

        Vec3 xi = h.tangential;
        const Vec3 f_t = tangential_spring_force(
            xi, n, l.v_t, s_t, p.mu_s * load, dt, [&] { return tsuji_damping_coefficient(p.beta, s_t, c.m_eff); },
            p.tangential_law);
        h.tangential = xi;

        ContactForce out;
        out.normal_force = f_n;
        out.force = f_n * n + f_t;
        out.rolling_torque = rolling_resistance_torque(p, load, s_n, c, f_t, h.rolling, dt);
        return out;
    }
};

// Effective moduli of two materials (E, nu each) and the pair's interaction
// coefficients. For a wall the wall's own material is used, as MUSEN does.
KIESEL_HDI HertzMindlin::Params make_hertz_mindlin_params(real e1, real nu1, real e2, real nu2, real restitution,
                                                          real mu_s, real mu_r) {
    HertzMindlin::Params p;
    p.e_star = 1.0 / ((1 - nu1 * nu1) / e1 + (1 - nu2 * nu2) / e2);
    const real g1 = e1 / (2 * (1 + nu1)), g2 = e2 / (2 * (1 + nu2));
    p.g_star = 1.0 / ((2 - nu1) / g1 + (2 - nu2) / g2);
    const real ln_e = log(restitution);
    p.beta = ln_e / sqrt(kPi2 + ln_e * ln_e);
    p.mu_s = mu_s;
    p.mu_r = mu_r;
    return p;
}

}  // namespace kiesel::models

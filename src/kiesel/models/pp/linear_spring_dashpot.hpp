#pragma once
#include <cmath>

#include "kiesel/core/constants.hpp"
#include "kiesel/models/contact_state.hpp"
#include "kiesel/models/parts/rolling_resistance.hpp"
#include "kiesel/models/parts/tangential_spring.hpp"

namespace kiesel::models {

// Linear spring-dashpot contact (Cundall & Strack 1979) with the damping
// ratio that gives exactly the pair's restitution coefficient e:
//   zeta = -ln e / sqrt(pi^2 + ln^2 e),  c_n = 2 zeta sqrt(k_n m*)
//   F_n  = k_n d - c_n v_n                        (not clipped at zero)
//   xi  <- rotate(xi) + v_t dt,  F_t = -k_t xi - c_t v_t,  c_t = 2 zeta sqrt(k_t (2/7) m*)
//   |F_t| <= mu_s k_n d (Coulomb on the whole F_t, with the elastic normal
//   force as the load: tangential_spring.hpp), |M_r| <= mu_r k_n d R*
// The normal force is a damped linear oscillator for as long as d > 0; its
// free half-period ends with the rebound speed e times the approach speed
// for every speed and mass. Clipping the force at zero (it turns attractive,
// -c_n v_n, as d returns to 0) would end the contact early and give more
// than e, so it is not clipped, as in hertz_mindlin.
// (2/7) m* is the tangential effective mass of two solid spheres (and of a
// sphere on a wall), 1/m_t = sum (1/m + R^2/I): with k_t = (2/7) k_n the
// tangential and normal oscillations have the same period, and c_t gives the
// tangential oscillation the same damping ratio.
// Uses the tangential spring xi [m]; not `aux`.
struct LinearSpringDashpot {
    static constexpr const char* kName = "linear_spring_dashpot";

    struct Params {
        real k_n = 0;   // N/m, normal stiffness
        real k_t = 0;   // N/m, tangential stiffness
        real zeta = 0;  // -, damping ratio from the restitution coefficient (>= 0)
        real mu_s = 0;  // -, sliding friction
        real mu_r = 0;  // -, rolling friction
        TangentialLaw tangential_law = TangentialLaw::Coulomb;      // parts/tangential_spring.hpp
        RollingModel rolling_model = RollingModel::ConstantTorque;  // parts/rolling_resistance.hpp
        real rolling_damping = 0;                                   // -, eta_r of rolling_model epsd
    };

    using History = PairHistory;

    KIESEL_HDI static ContactForce evaluate(const Params& p, const ContactState& c, History& h, real dt) {
        if (c.overlap <= 0) {
            h.tangential = Vec3{};
            h.rolling = Vec3{};
            return {};
        }
        const Vec3& n = c.normal;
        const real v_n = dot(c.rel_velocity, n);
        const Vec3 v_t = c.rel_velocity - v_n * n;
        const real f_elastic = p.k_n * c.overlap;
        const real f_n = f_elastic - 2 * p.zeta * sqrt(p.k_n * c.m_eff) * v_n;
        const real load = friction_load(p.tangential_law, f_elastic, f_n);

        Vec3 f_t;
        if (p.k_t > 0) {
            // Tangential mass (2/7) m*: the same damping ratio as the normal direction.
            constexpr real kTwoSevenths = 2.0 / 7.0;
            Vec3 xi = h.tangential;
            f_t = tangential_spring_force(
                xi, n, v_t, p.k_t, p.mu_s * load, dt,
                [&] { return -(2 * p.zeta * sqrt(p.k_t * kTwoSevenths * c.m_eff)); }, p.tangential_law);
            h.tangential = xi;
        } else {
            h.tangential = Vec3{};  // no tangential spring: nothing to remember
        }

        ContactForce out;
        out.normal_force = f_n;
        out.force = f_n * n + f_t;
        out.rolling_torque = rolling_resistance_torque(p, load, p.k_n, c, f_t, h.rolling, dt);
        return out;
    }
};

// Damping ratio of the linear oscillator whose rebound is e (0 < e <= 1).
KIESEL_HDI real linear_damping_ratio(real restitution) {
    const real ln_e = log(restitution);
    return -ln_e / sqrt(kPi2 + ln_e * ln_e);
}

}  // namespace kiesel::models

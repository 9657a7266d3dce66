#pragma once
#include <cmath>

#include "kiesel/models/contact_state.hpp"
#include "kiesel/models/parts/rolling_resistance.hpp"

namespace kiesel::models {

// Purely elastic Hertz contact with an incremental Mindlin tangential force,
// as MUSEN's ModelPPHertz:
//   F_n = (4/3) E* sqrt(R*) d^(3/2)            (no damping: restitution 1)
//   k_t = 8 G* a,  a = sqrt(R* d)
//   F_t <- rotate(F_t) - k_t v_t dt,  |F_t| <= mu_s F_n
//   |M_r| <= mu_r F_n R*   (rolling_resistance.hpp)
// With no damping F_n is elastic and never tensile, and there is no
// dashpot to cap: the Coulomb law holds for the whole tangential force.
// The tangential force is built up in increments of the current stiffness
// rather than as -k_t xi from a total displacement: with k_t growing with d,
// the total form would change F_t (and do work) when only the normal overlap
// changes, the incremental one only when the surfaces slide. So the history
// keeps the force itself: PairHistory::tangential holds F_t in N here (not a
// displacement); `aux` is unused.
struct Hertz {
    static constexpr const char* kName = "hertz";

    struct Params {
        real e_star = 0;                                            // Pa, effective Young's modulus
        real g_star = 0;                                            // Pa, effective shear modulus
        real mu_s = 0;                                              // -, sliding friction
        real mu_r = 0;                                              // -, rolling friction
        RollingModel rolling_model = RollingModel::ConstantTorque;  // parts/rolling_resistance.hpp
        real rolling_damping = 0;                                   // -, eta_r of rolling_model epsd
    };

    using History = PairHistory;

    KIESEL_HDI static ContactForce evaluate(const Params& p, const ContactState& c, History& h, real dt) {
        if (c.overlap <= 0) {  // in range but apart: no force, no tangential memory
            h.tangential = Vec3{};
            h.rolling = Vec3{};
            return {};
        }
        const Vec3& n = c.normal;
        const real a = sqrt(c.r_eff * c.overlap);                 // Hertz contact radius
        const real f_n = (4.0 / 3.0) * p.e_star * a * c.overlap;  // a d = sqrt(R*) d^(3/2)
        const real k_t = 8 * p.g_star * a;
        const Vec3 v_t = c.rel_velocity - dot(c.rel_velocity, n) * n;

        // Old force into the current tangent plane (length kept), plus this step's increment.
        Vec3 f_t = h.tangential;
        const real len2 = norm2(f_t);
        if (len2 > 0) {
            f_t = f_t - dot(f_t, n) * n;
            const real proj2 = norm2(f_t);
            if (proj2 > 0) f_t = f_t * sqrt(len2 / proj2);
        }
        f_t -= (k_t * dt) * v_t;
        const real f_t_max = p.mu_s * f_n;
        const real f_t_len2 = norm2(f_t);
        if (f_t_len2 > f_t_max * f_t_max) f_t = f_t * (f_t_max / sqrt(f_t_len2));  // gross sliding
        h.tangential = f_t;

        ContactForce out;
        out.normal_force = f_n;
        out.force = f_n * n + f_t;
        out.rolling_torque = rolling_resistance_torque(p, f_n, 2 * p.e_star * a, c, f_t, h.rolling, dt);
        return out;
    }
};

}  // namespace kiesel::models

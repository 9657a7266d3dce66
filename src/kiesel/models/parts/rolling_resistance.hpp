#pragma once
#include <cstdint>

#include "kiesel/core/vec3.hpp"
#include "kiesel/models/contact_state.hpp"

namespace kiesel::models {

// The rolling resistance of the contact models (model parameter
// `rolling_model`), shared by hertz, hertz_mindlin, linear_spring_dashpot,
// jkr and popov_jkr and the variants built on them. Both act on the
// relative angular velocity w = w_i - w_partner and are bounded by
//   M_max = mu_r L R*
// for the model's friction load L (the one of its Coulomb cap).
enum class RollingModel : std::uint8_t {
    // Ai et al. 2011, model A (as MUSEN): M_r = -M_max w' / |w'|. Where that
    // would reverse the relative spin within the step, M_r is the torque
    // that stops it: the rolling analogue of the Coulomb cap. w' is the
    // relative spin at the end of the step from w and this contact's own
    // tangential force (its torques on both bodies), so that a sphere at
    // rest under a tangential load (an incline below the rolling-friction
    // angle) stays at rest instead of flipping its spin every step and
    // creeping. Exact for a body with one contact; a body with several is
    // stopped by each contact in turn and may overshoot, but never by more
    // than M_max per contact. No history.
    ConstantTorque = 0,
    // Ai et al. 2011, model C, the elastic-plastic spring-dashpot ("EPSD"):
    // a rolling spring M_k <- M_k - k_r w dt, k_r = 2.25 mu_r^2 R*^2 k_n
    // (k_n the model's normal contact stiffness), plus the dashpot -C_r w,
    // C_r = eta_r 2 sqrt(I_r k_r), I_r = [sum 1/(I + m R^2)]^-1 over the
    // two bodies (a wall adds nothing) and eta_r = `rolling_damping_ratio`.
    // As the tangential law, the cap M_max holds for the sum: beyond it the
    // torque is M_max along the sum and the spring carries it (full
    // mobilisation). Ai et al. cap the spring alone and drop the dashpot
    // there; from a standing start their dashpot, unbounded while the spring
    // builds up, brakes up to 24 M_max and a rolling sphere stops 2.8 % short
    // of the closed-form distance. The spring moment is kept as history
    // (PairHistory::rolling).
    Epsd = 1,
};

namespace detail {

// The torque while mu_r > 0 (rolling_resistance_torque below).
template <class Params>
KIESEL_HD KIESEL_NOINLINE Vec3 rolling_torque(const Params& p, real load, real k_n, const ContactState& c,
                                              const Vec3& f_t, Vec3& spring, real dt, bool pressed) {
    if (!pressed || !(load > 0)) {
        spring = Vec3{};
        return Vec3{};
    }
    const real m_max = p.mu_r * load * c.r_eff;
    const Vec3& w = c.rel_angular_velocity;
    // Solid spheres: I = 0.4 m R^2; a wall (mass 0) does not turn.
    const real inertia_i = 0.4 * c.mass_i * c.radius_i * c.radius_i;
    const real inertia_j = 0.4 * c.mass_j * c.radius_j * c.radius_j;
    if (p.rolling_model == RollingModel::Epsd) {
        const real k_r = 2.25 * p.mu_r * p.mu_r * c.r_eff * c.r_eff * k_n;
        const real rolling_i = inertia_i + c.mass_i * c.radius_i * c.radius_i;  // about the contact point
        const real rolling_j = inertia_j + c.mass_j * c.radius_j * c.radius_j;
        const real inv_i_r = (rolling_i > 0 ? 1 / rolling_i : 0) + (rolling_j > 0 ? 1 / rolling_j : 0);
        const real c_r = inv_i_r > 0 ? p.rolling_damping * 2 * sqrt(k_r / inv_i_r) : 0;
        spring -= (k_r * dt) * w;
        Vec3 m = spring - c_r * w;
        const real len2 = norm2(m);
        if (len2 > m_max * m_max) {  // fully mobilised: the cap, carried by the spring
            m = m * (m_max / sqrt(len2));
            spring = m;
        }
        return m;
    }
    spring = Vec3{};
    const real inv_i = inertia_i > 0 ? 1 / inertia_i : 0;
    const real inv_j = inertia_j > 0 ? 1 / inertia_j : 0;
    // The contact's tangential force turns i by -arm_i n x f_t and the
    // partner by -arm_j n x f_t (pair_contact.hpp, wall_contact.hpp).
    const Vec3 w_end = w - (dt * (c.arm_i * inv_i - c.arm_j * inv_j)) * cross(c.normal, f_t);
    const real w_len = norm(w_end);
    if (!(w_len > 0)) return Vec3{};
    const real inv_sum = inv_i + inv_j;
    if (inv_sum > 0 && w_len < m_max * dt * inv_sum) return w_end * (-1 / (dt * inv_sum));  // stops the spin
    return w_end * (-m_max / w_len);
}

}  // namespace detail

// The rolling torque on particle i (the partner gets its opposite) for
// the model's parameters p (mu_r, rolling_model, rolling_damping), the
// friction load `load`, the normal contact stiffness k_n (EPSD), the
// contact c, this contact's tangential force f_t on i and the rolling
// spring (history; cleared where the torque is off). Zero while mu_r is
// zero (the spring then stays as it is, zero) and where `pressed` is false.
// The law itself is out of line: most runs have mu_r = 0, and its code
// inlined into every contact model would keep the compiler from inlining
// the models into the contact loops.
template <class Params>
KIESEL_HDI Vec3 rolling_resistance_torque(const Params& p, real load, real k_n, const ContactState& c, const Vec3& f_t,
                                          Vec3& spring, real dt, bool pressed = true) {
    if (!(p.mu_r > 0)) return Vec3{};
    // Copies, made only here: the out-of-line call must not take the
    // address of the caller's contact state and force, which would make
    // the compiler keep them in memory on every contact's path.
    const ContactState c_here = c;
    const Vec3 f_t_here = f_t;
    return detail::rolling_torque(p, load, k_n, c_here, f_t_here, spring, dt, pressed);
}

}  // namespace kiesel::models

#pragma once
#include "kiesel/core/vec3.hpp"
#include "kiesel/models/contact_state.hpp"

namespace kiesel::models {

// Constant-torque rolling resistance (Ai et al. 2011, model A; as MUSEN),
// shared by hertz, hertz_mindlin, linear_spring_dashpot, jkr and popov_jkr:
//   M_r = -mu_r L R* w_rel / |w_rel|
// for the load L that presses the surfaces together (|F_n|, or the adhesive
// models' load including the pull-off force), with the model's rolling
// friction p.mu_r. Zero while mu_r or w_rel is zero, or where `pressed` is
// false. Forced inline: as a plain inline call the compiler orders the
// contact models' code differently (slower), so this keeps it as it was
// when each model wrote the torque itself.
template <class Params>
KIESEL_HDI __attribute__((always_inline)) Vec3 rolling_resistance_torque(const Params& p, real load,
                                                                         const ContactState& c, bool pressed = true) {
    const real w_len = norm(c.rel_angular_velocity);
    if (p.mu_r > 0 && w_len > 0 && pressed) return c.rel_angular_velocity * (-p.mu_r * load * c.r_eff / w_len);
    return Vec3{};
}

}  // namespace kiesel::models

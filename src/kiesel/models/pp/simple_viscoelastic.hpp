#pragma once
#include <cmath>

#include "kiesel/models/contact_state.hpp"

namespace kiesel::models {

// Normal-only linear viscoelastic contact, as MUSEN's
// ModelPPSimpleViscoElastic / ModelPWSimpleViscoElastic:
//   F_n = k_n d - c_n v_n   along n, for d > 0; no tangential force, no torque
// with the user's constant stiffness and damping coefficient (the same for
// every pair, unlike linear_spring_dashpot whose damping follows from e and
// m*). Not clipped at zero: the force turns attractive (-c_n v_n) at the end
// of a damped contact, which keeps the rebound of the damped oscillator,
// e = exp(-pi zeta / sqrt(1 - zeta^2)), zeta = c_n / (2 sqrt(k_n m*)).
// No history.
struct SimpleViscoElastic {
    static constexpr const char* kName = "simple_viscoelastic";

    struct Params {
        real k_n = 0;  // N/m, normal force coefficient
        real c_n = 0;  // N s/m, normal damping coefficient
    };

    using History = PairHistory;

    KIESEL_HDI static ContactForce evaluate(const Params& p, const ContactState& c, History&, real) {
        if (c.overlap <= 0) return {};
        const real f_n = p.k_n * c.overlap - p.c_n * dot(c.rel_velocity, c.normal);
        ContactForce out;
        out.normal_force = f_n;
        out.force = f_n * c.normal;
        return out;
    }
};

}  // namespace kiesel::models

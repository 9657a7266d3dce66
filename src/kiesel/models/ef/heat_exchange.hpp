#pragma once
// Convective and radiative heat exchange of every particle with an
// environment (furnace atmosphere, cooling gas) whose temperature ramps
// linearly from T_start at t_start to T_end at t_end and is constant outside:
//   Q = h A (T_env - T) + eps sigma A (T_env^4 - T^4),  A = 4 pi R^2
// Q in W into the particle; the engines integrate T += dt Q / (m c_p).
// The radiative difference is factored, T_env^4 - T^4 =
// (T_env - T)(T_env + T)(T_env^2 + T^2), so that it keeps its relative
// accuracy when T is close to T_env.
#include <cmath>

#include "kiesel/core/constants.hpp"
#include "kiesel/models/field_state.hpp"

namespace kiesel::models {

struct HeatExchange {
    static constexpr const char* kName = "heat_exchange";
    static constexpr real kStefanBoltzmann = 5.670374419e-8;  // W/(m^2 K^4), CODATA 2018 (exact)

    struct Params {
        real h = 0;                           // W/(m^2 K), heat transfer coefficient
        real emissivity = 0;                  // -
        real t_start_env = 0, t_end_env = 0;  // K, environment temperature at the ramp's ends
        double time_start = 0, time_end = 0;  // s, the ramp (time_start <= time_end)
    };

    // The environment's temperature at time t.
    KIESEL_HDI static real environment(const Params& p, double t) {
        if (t < p.time_start) return p.t_start_env;
        if (t >= p.time_end) return p.t_end_env;  // also a step (time_end == time_start)
        const real f = static_cast<real>((t - p.time_start) / (p.time_end - p.time_start));
        return p.t_start_env + f * (p.t_end_env - p.t_start_env);
    }

    KIESEL_HDI static FieldResult evaluate(const Params& p, const FieldState& s, real /*dt*/) {
        const real te = environment(p, s.time);
        const real t = s.temperature;
        const real area = 4 * kPi * s.radius * s.radius;
        const real radiative = p.emissivity * kStefanBoltzmann * (te + t) * (te * te + t * t);  // W/(m^2 K)
        FieldResult r;
        r.heat = area * (te - t) * (p.h + radiative);
        return r;
    }
};

}  // namespace kiesel::models

#pragma once
#include <cmath>

#include "kiesel/core/constants.hpp"
#include "kiesel/models/contact_state.hpp"

namespace kiesel::models {

// Heat flow from a wall held at a fixed temperature into a particle
// touching it (particle-wall, additive), as MUSEN's ModelPWHeatTransfer:
//   Q = f h pi R d (T_wall - T)   into the particle
// through the Hertz contact area pi a^2 = pi R d, with the heat transfer
// coefficient h [W/(m^2 K)] and the resistivity factor f [-]. The wall is a
// heat bath: its temperature does not change. No heat flows while the
// particle does not overlap the wall.
struct HeatTransfer {
    static constexpr const char* kName = "heat_transfer";

    struct Params {
        real wall_temperature = 0;  // K
        real coefficient = 0;       // W/(m^2 K), f h
    };

    KIESEL_HDI static ContactForce evaluate(const Params& p, const ContactState& c, real /*dt*/) {
        ContactForce out;
        if (c.overlap <= 0) return out;
        out.heat = p.coefficient * kPi * c.r_eff * c.overlap * (p.wall_temperature - c.temperature_i);
        return out;
    }
};

}  // namespace kiesel::models

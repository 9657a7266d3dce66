#pragma once
#include <cmath>

#include "kiesel/models/contact_state.hpp"

namespace kiesel::models {

// Heat conduction through the contact area of two particles (additive):
//   Q = 2 k a (T_j - T_i)   into i,   a = sqrt(R* d)   (the Hertz contact radius)
// the steady conductance of a circular contact of radius a between two
// half-spaces (Batchelor & O'Brien 1977), with k = 2 k_i k_j / (k_i + k_j),
// the harmonic mean of the materials' conductivities (the two constriction
// resistances 1/(4 k_i a) and 1/(4 k_j a) in series), times a scaling
// factor (e.g. to correct a contact radius made too large by a softened
// Young's modulus). No heat flows while the particles do not overlap.
struct HeatConduction {
    static constexpr const char* kName = "heat_conduction";

    struct Params {
        real conductivity = 0;  // W/(m K), scaling factor times the harmonic mean
    };

    KIESEL_HDI static ContactForce evaluate(const Params& p, const ContactState& c, real /*dt*/) {
        ContactForce out;
        if (c.overlap <= 0) return out;
        out.heat = 2 * p.conductivity * sqrt(c.r_eff * c.overlap) * (c.temperature_j - c.temperature_i);
        return out;
    }
};

}  // namespace kiesel::models

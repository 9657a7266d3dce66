#pragma once
#include "kiesel/models/sb/bond_inputs.hpp"

namespace kiesel::models {

// Heat conduction through a solid bond (MUSEN's ModelSBHeatConduction), an
// additive bond model: Fourier's law along the bond cylinder,
//   Q = f k A (T_j - T_i) / L   into i (j loses it), W,
// k the bond material's thermal conductivity, A = pi d^2 / 4, L the current
// centre distance (MUSEN's choice, kept: the bond spans centre to centre as
// its stiffness E A / L0 does, and the particles are isothermal lumps), f a
// scaling factor. The mechanical model decides whether the bond is intact;
// SolidBondLaw (bond_law.hpp) calls this only for an intact one.
struct BondHeatConduction {
    static constexpr const char* kName = "heat_conduction";

    struct Params {
        real conductivity = 0;  // W/(m K), f k
    };

    KIESEL_HDI static real evaluate(const Params& p, const BondInputs& in) {
        return p.conductivity * in.geometry.area * (in.temperature_j - in.temperature_i) / in.kinematics.length;
    }
};

}  // namespace kiesel::models
